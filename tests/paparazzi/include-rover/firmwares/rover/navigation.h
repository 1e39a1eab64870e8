/*
 * Host stub of Paparazzi's firmwares/rover/navigation.h (rover firmware) for the gvf_dcf glue tests:
 * the nav state's mode, the waypoint accessors and the NAV autopilot mode of the rover examples.
 * Declares only what the glue uses, with Paparazzi's names (written for these tests).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef ROVER_NAVIGATION_H
#define ROVER_NAVIGATION_H

#include "std.h"
#include "modules/nav/common_nav.h"

#define NAV_MODE_WAYPOINT 0
#define NAV_MODE_ROUTE 1
#define NAV_MODE_CIRCLE 2

/* the rover autopilot's mode the airframes name MODE_AUTO2 */
#define AP_MODE_NAV 2

struct RoverNavigation {
  uint8_t mode;
};

extern struct RoverNavigation nav;

#endif
