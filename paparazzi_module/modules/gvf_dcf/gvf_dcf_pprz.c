/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_pprz.c
 *
 * Paparazzi glue of the gvf_dcf Rust library, for fixed-wing aircraft and rovers: the module's file.
 * It holds the module's state (the library's state, the GCS settings, the diagnostics), the airframe
 * defines with their defaults, and the init that hands them to the library. Every navigation tick
 * `distributed_circular()` (gvf_dcf_nav.c) reads the state estimate, hands plain values to
 * `gvf_dcf_step()` and, in AUTO2 only, flies the command it returns (gvf_dcf_control.c). All the
 * mathematics is in the library; the module's files only move data between Paparazzi and the library.
 *
 * The same files serve both GVF layouts of Paparazzi, chosen at compile time from the headers of the
 * modules the aircraft loads (generated/modules.h includes them; nothing for the user to set): see
 * gvf_dcf_control.c.
 */

/* the header beside this file: found both in a Paparazzi tree (sw/airborne/modules/gvf_dcf/) and out of
 * tree (PAPARAZZI_MODULES_PATH/modules/gvf_dcf/) */
#include "gvf_dcf_pprz.h"
#include "gvf_dcf_telemetry.h"
#include "gvf_dcf_wind.h"

#include <string.h>

#include "generated/airframe.h"
#include "modules/datalink/downlink.h"

/* Airframe defines (section prefix DCF_), upstream names and defaults: all of them here, beside the
 * init that reads them (the module XML's DCF section documents the same defaults). */
#ifndef DCF_MAX_NEIGHBORS
#define DCF_MAX_NEIGHBORS 4
#endif
#if DCF_MAX_NEIGHBORS > GVF_DCF_MAX_NEIGHBORS
#error "DCF_MAX_NEIGHBORS exceeds the library's GVF_DCF_MAX_NEIGHBORS"
#endif

#ifndef DCF_GAIN_K
#define DCF_GAIN_K 10.f
#endif

#ifndef DCF_RADIUS
#define DCF_RADIUS 80.f
#endif

#ifndef DCF_TIMEOUT
#define DCF_TIMEOUT 1500
#endif

/* upstream documents DCF_BROAD_TIME but reads DCF_BROADTIME: accept both */
#if !defined(DCF_BROADTIME) && defined(DCF_BROAD_TIME)
#define DCF_BROADTIME DCF_BROAD_TIME
#endif
#ifndef DCF_BROADTIME
#define DCF_BROADTIME 200
#endif

/* GVF gains and direction of the tracker */
#ifndef DCF_KE
#define DCF_KE 1.f
#endif

#ifndef DCF_KN
#define DCF_KN 1.f
#endif

#ifndef DCF_S
#define DCF_S 1
#endif

/* Roll limit inside the library [rad]; the glue also bounds with h_ctl_roll_max_setpoint. */
#ifndef DCF_ROLL_MAX
#define DCF_ROLL_MAX GVF_DCF_MAX_ROLL_RAD
#endif

/* 1: predict neighbour phases forward by their age, 0: use them as received (upstream) */
#ifndef DCF_PREDICT_PHASE
#define DCF_PREDICT_PHASE 1
#endif

/* What the circle formation knows of the wind (gvf_dcf_step_wind): 0 none (gvf_dcf_step, upstream's
 * law), 1 Paparazzi's state (stateGetHorizontalWindspeed_f and stateGetAirspeed_f: a wind estimator
 * or air-data module must fill them), 2 the library's on-board estimate from the ground velocity */
#ifndef DCF_WIND_SOURCE
#define DCF_WIND_SOURCE 0
#endif

/* strongest wind accounted for, as a share of the airspeed (a stronger one is scaled down to it) */
#ifndef DCF_WIND_RATIO_MAX
#define DCF_WIND_RATIO_MAX 0.5f
#endif

/* time constant of the on-board wind estimate [s] */
#ifndef DCF_WIND_TAU
#define DCF_WIND_TAU GVF_DCF_WIND_DEFAULT_TAU_S
#endif

/* the link's latency: a DCF_THETA was measured this long before it arrived [ms] */
#ifndef DCF_LINK_LATENCY
#define DCF_LINK_LATENCY 0
#endif

/* a DCF_THETA further than this from its prediction (late or reordered) is kept out; 0 turns the gate
 * off [rad] */
#ifndef DCF_PHASE_GATE
#define DCF_PHASE_GATE 0.35f
#endif

/* Send the GVF telemetry message while one of the module's flight-plan functions flies (as the GVF
 * module does for its own trajectories: both stay silent when the other one flies). */
#ifndef DCF_SEND_GVF_TELEMETRY
#define DCF_SEND_GVF_TELEMETRY TRUE
#endif

/* A rover's course is its heading (psi), whatever its speed: below this speed the glue hands the
 * library this speed along the heading, so that the course stays defined when it stops [m/s] */
#ifndef DCF_ROVER_MIN_SPEED
#define DCF_ROVER_MIN_SPEED 0.1f
#endif

const float gvf_dcf_pprz_rover_min_speed_mps = DCF_ROVER_MIN_SPEED;
struct GvfDcfControl dcf_control;
struct GvfDcfPprz gvf_dcf_pprz;
struct gvf_dcf_state gvf_dcf_pprz_state;
struct gvf_dcf_tick_output gvf_dcf_pprz_last;

/* ---------------------------------------------------------------- shared helpers */

static size_t append(char *dst, size_t len, size_t cap, const char *src)
{
  while (*src != '\0' && len + 1 < cap) {
    dst[len++] = *src++;
  }
  dst[len] = '\0';
  return len;
}

void gvf_dcf_pprz_report_refusal(const char *what, gvf_dcf_status status)
{
  char text[96];
  size_t len = 0;
  gvf_dcf_pprz.last_refusal = status;
  len = append(text, len, sizeof(text), "gvf_dcf: ");
  len = append(text, len, sizeof(text), what);
  len = append(text, len, sizeof(text), " refused: ");
  len = append(text, len, sizeof(text), gvf_dcf_status_name(status));
  pprz_msg_send_INFO_MSG(&(DefaultChannel).trans_tx, &(DefaultDevice).device, AC_ID,
                         (uint8_t)len, text);
}

void gvf_dcf_pprz_refuse_setting(const char *what, gvf_dcf_status status)
{
  gvf_dcf_pprz.refused_settings++;
  gvf_dcf_pprz_report_refusal(what, status);
}

uint32_t gvf_dcf_pprz_shape(void)
{
  uint32_t shape = GVF_DCF_SHAPE_CIRCLE;
  (void)gvf_dcf_get_shape(&gvf_dcf_pprz_state, &shape);
  return shape;
}

bool gvf_dcf_pprz_same_float(float a, float b)
{
  return memcmp(&a, &b, sizeof(a)) == 0;
}

/* ---------------------------------------------------------------- init */

/* The library's configuration from the airframe defines. */
static void airframe_config(struct gvf_dcf_config *config)
{
  gvf_dcf_config_default(config);
  config->radius_m = DCF_RADIUS;
  config->gain_k = DCF_GAIN_K;
  config->gain_ke = DCF_KE;
  config->gain_kn = DCF_KN;
  config->direction = DCF_S;
  config->roll_max_rad = DCF_ROLL_MAX;
  config->timeout_ms = DCF_TIMEOUT;
  config->max_neighbors = DCF_MAX_NEIGHBORS;
  config->predict_phase = DCF_PREDICT_PHASE;
}

void gvf_dcf_pprz_init(void)
{
  struct gvf_dcf_config config;
  gvf_dcf_status status;

  memset(&gvf_dcf_pprz, 0, sizeof(gvf_dcf_pprz));
  memset(&dcf_control, 0, sizeof(dcf_control));
  /* the kept output: zero values and a valid struct_size (copies of library outputs keep it) */
  gvf_dcf_tick_output_init(&gvf_dcf_pprz_last);
  gvf_dcf_pprz_telemetry_reset();
  gvf_dcf_pprz_nav_reset();

  airframe_config(&config);
  status = gvf_dcf_init(&gvf_dcf_pprz_state, AC_ID, &config);
  if (status != GVF_DCF_STATUS_OK) {
    /* an airframe value out of range: fly the library defaults and say so */
    gvf_dcf_pprz_refuse_setting("airframe DCF config", status);
    gvf_dcf_config_default(&config);
    gvf_dcf_init(&gvf_dcf_pprz_state, AC_ID, &config);
  }
  dcf_control.broadtime = DCF_BROADTIME;

  gvf_dcf_pprz_wind_reset(DCF_WIND_TAU);
  status = gvf_dcf_set_wind_bound(&gvf_dcf_pprz_state, DCF_WIND_RATIO_MAX);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_refuse_setting("airframe DCF_WIND_RATIO_MAX", status);
  }
  status = gvf_dcf_set_link(&gvf_dcf_pprz_state, DCF_LINK_LATENCY, DCF_PHASE_GATE);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_refuse_setting("airframe DCF_LINK_LATENCY/DCF_PHASE_GATE", status);
  }
  dcf_control.wind_source = DCF_WIND_SOURCE;
  gvf_dcf_pprz.step_status = GVF_DCF_STATUS_OK;
  gvf_dcf_pprz.radius_cmd = config.radius_m;
  /* the circle flies: the radius setting starts at the configuration's */
  gvf_dcf_pprz_settings_from_config();

  gvf_dcf_pprz_telemetry_register(DCF_SEND_GVF_TELEMETRY);
}
