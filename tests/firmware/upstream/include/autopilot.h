/* Stub of Paparazzi's autopilot.h for scripts/upstream-bench (autopilot_get_mode is out of line in
 * Paparazzi too).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef AUTOPILOT_H
#define AUTOPILOT_H

#include "std.h"
#include "state.h"
#include "generated/airframe.h"

#define AP_MODE_MANUAL 0
#define AP_MODE_AUTO1 1
#define AP_MODE_AUTO2 2

extern uint8_t autopilot_get_mode(void);

#endif
