/* Stub of Paparazzi's modules/nav/common_nav.h for scripts/upstream-bench: the waypoints as the
 * generated flight plan holds them.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef COMMON_NAV_H
#define COMMON_NAV_H

#include "std.h"
#include "state.h"
#include "mcu_periph/sys_time.h"

struct point {
  float x; /* east [m] */
  float y; /* north [m] */
  float a; /* altitude [m] */
};

extern struct point waypoints[];

#define WaypointX(_wp) (waypoints[_wp].x)
#define WaypointY(_wp) (waypoints[_wp].y)
#define WaypointAlt(_wp) (waypoints[_wp].a)

#endif
