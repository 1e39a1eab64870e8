/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_nav.h
 *
 * The gvf_dcf module's flight-plan functions: the formation (upstream's distributed_circular, and
 * distributed_elliptical) and plain GVF orbits for standby.
 */

#ifndef GVF_DCF_NAV_H
#define GVF_DCF_NAV_H

#include "std.h"

/** Flight-plan function (upstream name and signature): fly the formation circle of radius
 *  dcf_control.radius around `wp`. Always returns true (keep calling). */
extern bool distributed_circular(uint8_t wp);

/** Flight-plan function: fly the formation on the ellipse around `wp` of semi-axes `a` (along east
 *  before the rotation) and `b` [m], turned clockwise by `alpha` [rad] (the unit and sense of the
 *  GVF module's gvf_ellipse_wp and of its GVF telemetry). The formation scales it: each aircraft
 *  tracks a + u, (b/a)(a + u); the phase sent in DCF_THETA is the share of the perimeter. Every
 *  aircraft of the formation must fly the same ellipse. The library tabulates the ellipse when the
 *  arguments change; a refused one (axes out of range, b/a outside [0.05, 20], or the confinement
 *  bound min(1, b/a)(a - pi k N) >= 1 m) is reported with an INFO_MSG and the aircraft keeps the
 *  formation it flies. Always returns true. */
extern bool distributed_elliptical(uint8_t wp, float a, float b, float alpha);

/** Flight-plan functions for standby orbits: a plain GVF circle of `radius` [m] around `wp`, and an
 *  ellipse of semi-axes `a`, `b` [m] rotated clockwise by `alpha` [rad] (as gvf_ellipse_wp), flown
 *  with the module's ke, kn and s. (The library's own gvf_dcf_gvf_circle/gvf_dcf_gvf_ellipse are the
 *  C API these call.) Always return true. */
extern bool gvf_dcf_circle_wp(uint8_t wp, float radius);
extern bool gvf_dcf_ellipse_wp(uint8_t wp, float a, float b, float alpha);

/** Used by the module's init: nothing requested, nothing broadcast yet. */
extern void gvf_dcf_pprz_nav_reset(void);

#endif /* GVF_DCF_NAV_H */
