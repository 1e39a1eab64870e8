/* Stub of Paparazzi's firmwares/fixedwing/guidance/guidance_v_n.h for scripts/upstream-bench (the
 * 2025 GVF's 3D control writes these; the circle tick does not).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef GUIDANCE_V_N_H
#define GUIDANCE_V_N_H

#include <stdint.h>

#define V_CTL_MODE_AUTO_CLIMB 2
#define V_CTL_SPEED_THROTTLE 0

extern uint8_t v_ctl_mode;
extern uint8_t v_ctl_speed_mode;
extern float v_ctl_climb_setpoint; /* [m/s] */

#endif
