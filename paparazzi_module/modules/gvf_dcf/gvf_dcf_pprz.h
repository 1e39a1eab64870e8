/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_pprz.h
 *
 * Paparazzi glue of the gvf_dcf Rust library: guidance-vector-field circle tracking and the
 * distributed circular formation (DCF) of Garcia de Marina et al., "Circular formation control of
 * fixed-wing UAVs with constant speeds". Drop-in replacement for the upstream
 * `distributed_circular_formation` module: same flight-plan function, messages and airframe defines.
 */

#ifndef GVF_DCF_PPRZ_H
#define GVF_DCF_PPRZ_H

#include "std.h"
#include "gvf_dcf.h"

/** The module's GCS settings, under upstream's variable name `dcf_control` and field names (k, radius,
 *  timeout, theta, broadtime), so that saved settings and control panels made for upstream keep working.
 *  They always mirror the library's configuration: a change the library refuses leaves the previous
 *  value. When the GVF module is loaded, ke, kn and s follow its ellipse gains and direction
 *  (gvf_ellipse_par.ke, gvf_ellipse_par.kn, gvf_control.s), as upstream's DCF does. */
struct GvfDcfControl {
  float k;                  ///< formation gain [m/rad]
  float radius;             ///< nominal radius of the formation circle [m] (an ellipse's size is the flight plan's)
  uint16_t timeout;         ///< neighbour phase timeout [ms]
  float theta;              ///< own phase about the centre at the last tick [rad] (read only)
  uint16_t broadtime;       ///< DCF_THETA broadcast period [ms]
  float ke;                 ///< GVF gain ke
  float kn;                 ///< GVF gain kn [1/s]
  int8_t s;                 ///< direction: +1 clockwise, -1 counter-clockwise
  uint8_t wind_source;      ///< the circle formation's wind: 0 none, 1 Paparazzi's state, 2 on-board estimate
  uint16_t latency;         ///< the link's latency: DCF_THETA is aged by it [ms]
  float gate;               ///< a DCF_THETA further than this from its prediction is kept out (0: off) [rad]
};

extern struct GvfDcfControl dcf_control;

/** Diagnostics of the module (not settings: nothing here can be written from the GCS). */
struct GvfDcfPprz {
  float radius_cmd;         ///< radius tracked at the last tick [m]
  gvf_dcf_status step_status;   ///< status of the last navigation tick
  gvf_dcf_status last_refusal;  ///< status of the last refused setting or registration
  uint16_t refused_settings;    ///< GCS setting changes refused by the library
  uint16_t refused_registrations; ///< DCF_REG_TABLE registrations refused (table full, confinement...)
  uint16_t unknown_thetas;      ///< DCF_THETA received from aircraft not in the table
  uint16_t step_failures;       ///< ticks whose status was neither OK nor DEGENERATE (command kept)
  uint32_t last_flown_ms;       ///< when a flight-plan function of the module last ran [ms]
  float ellipse_a;              ///< the formation ellipse the library flies: semi-axis a [m]
  float ellipse_b;              ///< semi-axis b [m]
  float ellipse_alpha;          ///< clockwise rotation [rad]
  uint16_t gated_thetas;        ///< DCF_THETA kept out by the phase gate (late or reordered)
  bool wind_active;             ///< the circle formation flies the wind tick (a wind is accounted for)
  gvf_dcf_status wind_status;   ///< status of the last wind handed over (NOT_READY: the estimate waits for a lap)
  float wind_east;              ///< the wind accounted for, towards the east [m/s]
  float wind_north;             ///< towards the north [m/s]
  float airspeed;               ///< the airspeed it was accounted for with [m/s]
};

extern struct GvfDcfPprz gvf_dcf_pprz;

/** The library's state (configuration and neighbour table). */
extern struct gvf_dcf_state gvf_dcf_pprz_state;

/** Output of the last successful formation tick (DCF telemetry reads its errors). */
extern struct gvf_dcf_tick_output gvf_dcf_pprz_last;

/** Module init: builds the configuration from the DCF_* airframe defines. */
extern void gvf_dcf_pprz_init(void);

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

/** Datalink handlers: `buf` points at the SENDER byte of the pprzlink v2 frame. */
extern void gvf_dcf_pprz_parse_reg_table(uint8_t *buf);
extern void gvf_dcf_pprz_parse_theta(uint8_t *buf);

/** GCS settings handlers (`header="gvf_dcf/gvf_dcf_pprz" handler="SetX"` in the module XML). */
extern void gvf_dcf_pprz_SetK(float k);
extern void gvf_dcf_pprz_SetRadius(float radius);
extern void gvf_dcf_pprz_SetTimeout(float timeout);
extern void gvf_dcf_pprz_SetBroadtime(float broadtime);
extern void gvf_dcf_pprz_SetKe(float ke);
extern void gvf_dcf_pprz_SetKn(float kn);
extern void gvf_dcf_pprz_SetS(float s);
extern void gvf_dcf_pprz_SetWindSource(float source);
extern void gvf_dcf_pprz_SetLatency(float latency);
extern void gvf_dcf_pprz_SetGate(float gate);

#endif /* GVF_DCF_PPRZ_H */
