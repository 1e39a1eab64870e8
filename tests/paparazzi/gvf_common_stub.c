/*
 * Stands for Paparazzi's gvf_common module in the gvf_dcf glue tests (written for these tests, from
 * what gvf_common does, not from its code). Built against whichever gvf_common.h the include path
 * finds:
 *  - the layout since 2025 (GVF_GRAVITY defined): the low-level control. In AUTO2 it sets the roll
 *    set point -k_roll atan(omega v / g / cos theta), bounded by h_ctl_roll_max_setpoint, and the
 *    lateral mode; in every mode it keeps omega in gvf_c_ctrl. It counts its calls;
 *  - the older layout: the globals only.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>

#include "pprz_stub.h"
#include "modules/guidance/gvf_common.h"

#if defined(GVF_GRAVITY)
gvf_common_ctrl gvf_c_ctrl;
gvf_common_info gvf_c_info;
gvf_common_params gvf_c_params = {1.f, 1.f};
uint8_t horizontal_mode;
unsigned stub_low_level_calls;

void gvf_low_level_control_2D(float omega)
{
  stub_low_level_calls++;
  if (autopilot_get_mode() == AP_MODE_AUTO2) {
    struct FloatEulers *att = stateGetNedToBodyEulers_f();
    float ground_speed = stateGetHorizontalSpeedNorm_f();
    lateral_mode = LATERAL_MODE_ROLL;
    h_ctl_roll_setpoint = -gvf_c_params.k_roll * atanf(omega * ground_speed / (float)GVF_GRAVITY / cosf(att->theta));
    BoundAbs(h_ctl_roll_setpoint, h_ctl_roll_max_setpoint);
  }
  gvf_c_ctrl.omega = omega;
}
#else
gvf_common_omega gvf_c_omega;
gvf_common_params gvf_c_info;
#endif
