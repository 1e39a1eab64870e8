/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_control.c
 *
 * The aircraft side of a gvf_dcf tick (see gvf_dcf_control.h): in AUTO2 only, the command the library
 * returns is flown, the roll set point of a fixed-wing aircraft, the turn rate a rover's steering
 * follows. The GVF layout of Paparazzi is chosen at compile time from the headers of the modules the
 * aircraft loads (generated/modules.h includes them; nothing for the user to set):
 *  - gvf_common with its low-level control (gvf_low_level_control_2D, gvf_c_ctrl, gvf_c_params.k_roll:
 *    Paparazzi since the 2025 GVF refactor, where the GVF module is gvf_classic): the command is flown
 *    through it, as the GVF module's own trajectories are, and gvf_c_ctrl.omega and gvf_c_info stay
 *    current;
 *  - gvf_common without it (the older layout, GVF module gvf_module): the glue flies the library's roll
 *    set point itself and keeps gvf_c_omega.omega and gvf_c_info current;
 *  - no gvf_common (a fixed-wing aircraft without any GVF module): the library's roll set point.
 */

#include "gvf_dcf_control.h"
#include "gvf_dcf_pprz.h"

#include <math.h>

#include "generated/airframe.h"
/* the headers of every module the aircraft loads: which GVF layout the tree has (the include guard
 * GVF_COMMON_H, gvf_common's gvf_setNavMode) */
#include "generated/modules.h"
#include "state.h"
#include "autopilot.h"

#if defined(ROVER_FIRMWARE)
#include "firmwares/rover/navigation.h"
#elif defined(FIXEDWING_FIRMWARE)
#include "firmwares/fixedwing/stabilization/stabilization_attitude.h"
#include "firmwares/fixedwing/autopilot_firmware.h"
#include "modules/nav/common_nav.h"
#else
#error "gvf_dcf: the module flies fixed-wing aircraft (firmware fixedwing) and rovers (firmware rover)"
#endif

/* gvf_common's low-level control (Paparazzi's GVF layout since 2025) defines gvf_setNavMode; the
 * older gvf_common holds the command only (gvf_c_omega). */
#if defined(GVF_COMMON_H) && defined(gvf_setNavMode)
#define GVF_DCF_LOW_LEVEL_IN_GVF_COMMON 1
#else
#define GVF_DCF_LOW_LEVEL_IN_GVF_COMMON 0
#endif

#if defined(ROVER_FIRMWARE)
#if !defined(GVF_COMMON_H)
#error "gvf_dcf: a rover's steering reads its turn rate from gvf_common: add the module gvf_common to the airframe"
#endif
/* the rover airframe's AUTOPILOT section names its AUTO2 mode (upstream's rover examples: AP_MODE_NAV) */
#ifdef MODE_AUTO2
#define GVF_DCF_AUTO2 MODE_AUTO2
#else
#define GVF_DCF_AUTO2 AP_MODE_NAV
#endif
#else
#define GVF_DCF_AUTO2 AP_MODE_AUTO2
#endif

void gvf_dcf_pprz_read_vehicle(struct gvf_dcf_vehicle *vehicle)
{
  struct EnuCoor_f *pos = stateGetPositionEnu_f();
  struct FloatEulers *att = stateGetNedToBodyEulers_f();
  vehicle->position_east_m = pos->x;
  vehicle->position_north_m = pos->y;
#if defined(ROVER_FIRMWARE)
  {
    /* a rover drives where it points: its course is its heading (as gvf_common takes it), which stays
     * meaningful when it is slow or stopped, where the direction of the ground velocity is noise */
    float speed = stateGetHorizontalSpeedNorm_f();
    if (!(speed >= gvf_dcf_pprz_rover_min_speed_mps)) {
      speed = gvf_dcf_pprz_rover_min_speed_mps;
    }
    vehicle->velocity_east_mps = speed * sinf(att->psi);
    vehicle->velocity_north_mps = speed * cosf(att->psi);
  }
#else
  {
    struct EnuCoor_f *vel = stateGetSpeedEnu_f();
    vehicle->velocity_east_mps = vel->x;
    vehicle->velocity_north_mps = vel->y;
  }
#endif
  vehicle->pitch_rad = att->theta;
}

bool gvf_dcf_pprz_fly(const struct gvf_dcf_gvf_output *gvf, float kappa)
{
  bool auto2 = autopilot_get_mode() == GVF_DCF_AUTO2;
#if defined(GVF_COMMON_H)
  gvf_c_info.kappa = kappa;
  gvf_c_info.ori_err = gvf->heading_error;
#else
  (void)kappa;
#endif
#if GVF_DCF_LOW_LEVEL_IN_GVF_COMMON
  /* gvf_common flies the turn rate: a fixed-wing aircraft's roll -k_roll atan(omega v / g / cos theta)
   * bounded by h_ctl_roll_max_setpoint in AUTO2, a rover's steering through gvf_c_ctrl.omega */
  gvf_low_level_control_2D(gvf->omega_rad_s);
#if defined(ROVER_FIRMWARE)
  if (auto2) {
    gvf_setNavMode(GVF_MODE_CIRCLE);
  }
#endif
#else
#if defined(GVF_COMMON_H)
  gvf_c_omega.omega = gvf->omega_rad_s;
#endif
#if defined(ROVER_FIRMWARE)
  if (auto2) {
    nav.mode = NAV_MODE_CIRCLE;
  }
#else
  if (auto2) {
    float roll_setpoint = gvf->roll_setpoint_rad;
    BoundAbs(roll_setpoint, h_ctl_roll_max_setpoint);
    h_ctl_roll_setpoint = roll_setpoint;
    lateral_mode = LATERAL_MODE_ROLL;
  }
#endif
#endif
  return auto2;
}
