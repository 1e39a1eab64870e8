/* Stub of Paparazzi's firmwares/fixedwing/stabilization/stabilization_attitude.h (and the lateral
 * mode of autopilot_firmware.h) for scripts/upstream-bench.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef STABILIZATION_ATTITUDE_FW_H
#define STABILIZATION_ATTITUDE_FW_H

#include <stdint.h>

#define LATERAL_MODE_MANUAL 0
#define LATERAL_MODE_ROLL_RATE 1
#define LATERAL_MODE_ROLL 2
#define LATERAL_MODE_COURSE 3

extern uint8_t lateral_mode;
extern float h_ctl_roll_setpoint;     /* [rad] */
extern float h_ctl_roll_max_setpoint; /* [rad] */

#endif
