/* Stub of Paparazzi's firmwares/fixedwing/nav.h for scripts/upstream-bench.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef FW_NAV_H
#define FW_NAV_H

#include "std.h"
#include "modules/nav/common_nav.h"

#define HORIZONTAL_MODE_WAYPOINT 0
#define HORIZONTAL_MODE_ROUTE 1
#define HORIZONTAL_MODE_CIRCLE 2

extern uint8_t horizontal_mode;

extern bool nav_approaching_xy(float x, float y, float from_x, float from_y, float approaching_time);

#endif
