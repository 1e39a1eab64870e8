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

/** A rover's speed floor (airframe define DCF_ROVER_MIN_SPEED) [m/s]: below it the glue hands the
 *  library this speed along the heading (gvf_dcf_control.c). */
extern const float gvf_dcf_pprz_rover_min_speed_mps;

/** Module init: builds the configuration from the DCF_* airframe defines and registers the
 *  telemetry. */
extern void gvf_dcf_pprz_init(void);

/* Shared by the module's files (gvf_dcf_pprz.c). */

/** Tells the ground, with an INFO_MSG, that the library refused `what` (kept in
 *  gvf_dcf_pprz.last_refusal). */
extern void gvf_dcf_pprz_report_refusal(const char *what, gvf_dcf_status status);

/** A refused setting: counted in gvf_dcf_pprz.refused_settings and reported. */
extern void gvf_dcf_pprz_refuse_setting(const char *what, gvf_dcf_status status);

/** The shape the library's state flies (GVF_DCF_SHAPE_CIRCLE or GVF_DCF_SHAPE_ELLIPSE): whatever the
 *  last change it accepted made it. */
extern uint32_t gvf_dcf_pprz_shape(void);

/** Bitwise equality: a NaN value the library refused once compares equal to itself. */
extern bool gvf_dcf_pprz_same_float(float a, float b);

/* The module's other files (the way Paparazzi splits a module; all beside this header):
 *   gvf_dcf_nav.c        flight-plan functions: distributed_circular, distributed_elliptical and the
 *                        standby orbits gvf_dcf_circle_wp, gvf_dcf_ellipse_wp;
 *   gvf_dcf_control.c    the aircraft side of a tick: the state estimate in, the command out (firmware
 *                        and GVF layout);
 *   gvf_dcf_datalink.c   DCF_REG_TABLE and DCF_THETA in, DCF_THETA out;
 *   gvf_dcf_settings.c   the GCS settings (one setter each) and the mirror of the library's config;
 *   gvf_dcf_wind.c       the circle formation's wind source (DCF_WIND_SOURCE);
 *   gvf_dcf_telemetry.c  the DCF and GVF telemetry messages.
 * This header declares everything a flight plan, the settings and the datalink call. */
#include "gvf_dcf_nav.h"
#include "gvf_dcf_datalink.h"
#include "gvf_dcf_settings.h"

#endif /* GVF_DCF_PPRZ_H */
