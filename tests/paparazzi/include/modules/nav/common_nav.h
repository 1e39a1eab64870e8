/*
 * Host stub of Paparazzi's modules/nav/common_nav.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef COMMON_NAV_H
#define COMMON_NAV_H

struct point {
  float x;
  float y;
  float a;
};

extern struct point waypoints[];

#define WaypointX(_wp) (waypoints[_wp].x)
#define WaypointY(_wp) (waypoints[_wp].y)

#endif
