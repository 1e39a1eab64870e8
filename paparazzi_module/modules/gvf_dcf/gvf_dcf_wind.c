/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_wind.c
 *
 * The gvf_dcf module's wind source (see gvf_dcf_wind.h). The library's state holds the wind it
 * accounts for; this file chooses it, from Paparazzi's state or the on-board estimate, and mirrors
 * it in gvf_dcf_pprz (wind_active, wind_status, wind_east, wind_north, airspeed).
 */

#include "gvf_dcf_wind.h"
#include "gvf_dcf_pprz.h"

#include <math.h>

#include "state.h"

/* the wind handed to the library at most this often (its phase is computed once per change) [ms] */
#define GVF_DCF_WIND_PERIOD_MS 1000

/* the on-board estimate is fed at most this long after its last update [ms] (a longer gap restarts
 * its clock) */
#define GVF_DCF_ESTIMATE_MAX_GAP_MS 1000

/* the on-board wind estimate (DCF_WIND_SOURCE 2), fed every formation tick */
static struct gvf_dcf_wind_estimator wind_estimator;
static uint32_t last_estimate_ms;
static bool estimate_started;
/* when the wind was last handed over */
static uint32_t last_wind_ms;
static bool wind_started;

void gvf_dcf_pprz_wind_reset(float tau_s)
{
  estimate_started = false;
  wind_started = false;
  last_estimate_ms = 0;
  last_wind_ms = 0;
  if (gvf_dcf_wind_estimator_init(&wind_estimator, tau_s) != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_report_refusal("airframe DCF_WIND_TAU", GVF_DCF_STATUS_INVALID_CONFIG);
    gvf_dcf_wind_estimator_init(&wind_estimator, GVF_DCF_WIND_DEFAULT_TAU_S);
  }
}

void gvf_dcf_pprz_wind_restart(void)
{
  wind_started = false;
}

void gvf_dcf_pprz_wind_forget(void)
{
  struct gvf_dcf_wind wind;
  gvf_dcf_wind_init(&wind);
  (void)gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  gvf_dcf_pprz.wind_active = false;
  wind_started = false;
}

/* The on-board estimate, fed with the ground velocity. */
static void feed_estimate(const struct gvf_dcf_vehicle *vehicle, uint32_t now_ms)
{
  uint32_t dt_ms = now_ms - last_estimate_ms;
  if (estimate_started && dt_ms > 0 && dt_ms <= GVF_DCF_ESTIMATE_MAX_GAP_MS) {
    (void)gvf_dcf_wind_estimator_update(&wind_estimator, vehicle->velocity_east_mps,
                                        vehicle->velocity_north_mps, (float)dt_ms * 0.001f);
  }
  estimate_started = true;
  last_estimate_ms = now_ms;
}

/* The wind of Paparazzi's state (DCF_WIND_SOURCE 1), with the airspeed it is accounted for with. */
static void wind_of_state(const struct gvf_dcf_vehicle *vehicle, struct gvf_dcf_wind *wind)
{
  struct FloatVect2 *w = stateGetHorizontalWindspeed_f(); /* x north, y east */
  float airspeed = stateGetAirspeed_f();
  wind->east_mps = w->y;
  wind->north_mps = w->x;
  if (!(airspeed >= 1.f)) {
    /* no airspeed sensor: the air velocity is the ground velocity less the wind */
    float ae = vehicle->velocity_east_mps - wind->east_mps;
    float an = vehicle->velocity_north_mps - wind->north_mps;
    airspeed = sqrtf(ae * ae + an * an);
  }
  wind->airspeed_mps = airspeed;
}

bool gvf_dcf_pprz_wind_follow(const struct gvf_dcf_vehicle *vehicle, uint32_t now_ms)
{
  struct gvf_dcf_wind wind;
  uint32_t active = 0;
  gvf_dcf_status status = GVF_DCF_STATUS_OK;

  if (dcf_control.wind_source == 2) {
    feed_estimate(vehicle, now_ms);
  }
  if (dcf_control.wind_source == 0) {
    if (gvf_dcf_pprz.wind_active) {
      gvf_dcf_pprz_wind_forget();
    }
    return false;
  }
  if (wind_started && (uint32_t)(now_ms - last_wind_ms) < GVF_DCF_WIND_PERIOD_MS) {
    return gvf_dcf_pprz.wind_active;
  }
  wind_started = true;
  last_wind_ms = now_ms;
  gvf_dcf_wind_init(&wind);
  if (dcf_control.wind_source == 1) {
    wind_of_state(vehicle, &wind);
  } else {
    status = gvf_dcf_wind_estimator_get(&wind_estimator, &wind);
  }
  if (status == GVF_DCF_STATUS_OK) {
    status = gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  }
  if (status != GVF_DCF_STATUS_OK) {
    /* not ready, or a wind the library refuses (NaN from a sensor): fly without it */
    gvf_dcf_wind_init(&wind);
    (void)gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  }
  gvf_dcf_pprz.wind_status = status;
  (void)gvf_dcf_get_wind(&gvf_dcf_pprz_state, &wind, &active);
  gvf_dcf_pprz.wind_east = wind.east_mps;
  gvf_dcf_pprz.wind_north = wind.north_mps;
  gvf_dcf_pprz.airspeed = wind.airspeed_mps;
  gvf_dcf_pprz.wind_active = active != 0;
  return gvf_dcf_pprz.wind_active;
}
