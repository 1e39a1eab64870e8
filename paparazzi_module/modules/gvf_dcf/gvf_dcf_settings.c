/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_settings.c
 *
 * The gvf_dcf module's GCS settings. `dcf_control` always mirrors the library's configuration: each
 * handler reads the current configuration, sets its own field, hands the whole configuration to the
 * library and mirrors back what the library holds (a refused change leaves the previous value and is
 * reported with an INFO_MSG). When the GVF module is loaded, ke, kn and s follow its ellipse gains and
 * direction, as upstream's DCF does.
 */

#include "gvf_dcf_pprz.h"
#include "gvf_dcf_wind.h"

/* the headers of every module the aircraft loads: whether a GVF module is loaded (their include
 * guards GVF_H, GVF_ELLIPSE_H) */
#include "generated/modules.h"

#if defined(GVF_H) && defined(GVF_ELLIPSE_H)
#define GVF_DCF_FOLLOWS_GVF_MODULE 1
#else
#define GVF_DCF_FOLLOWS_GVF_MODULE 0
#endif

/* see gvf_dcf_pprz_circle_radius() */
static float circle_radius_m;

float gvf_dcf_pprz_circle_radius(void)
{
  return circle_radius_m;
}

void gvf_dcf_pprz_settings_from_config(void)
{
  struct gvf_dcf_config config;
  uint32_t latency_ms = 0;
  float gate_rad = 0.f;

  gvf_dcf_config_default(&config);
  if (gvf_dcf_get_config(&gvf_dcf_pprz_state, &config) != GVF_DCF_STATUS_OK) {
    return;
  }
  if (gvf_dcf_pprz_shape() == GVF_DCF_SHAPE_CIRCLE) {
    /* an ellipse's size is the flight plan's: the setting stays the circle's radius */
    circle_radius_m = config.radius_m;
  }
  dcf_control.k = config.gain_k;
  dcf_control.radius = circle_radius_m;
  /* the library keeps timeouts of at most GVF_DCF_MAX_TIMEOUT_MS; the setting's range is 0..5000 */
  dcf_control.timeout = config.timeout_ms > UINT16_MAX ? UINT16_MAX : (uint16_t)config.timeout_ms;
  dcf_control.ke = config.gain_ke;
  dcf_control.kn = config.gain_kn;
  dcf_control.s = (int8_t)config.direction;
  if (gvf_dcf_get_link(&gvf_dcf_pprz_state, &latency_ms, &gate_rad) == GVF_DCF_STATUS_OK) {
    dcf_control.latency = latency_ms > UINT16_MAX ? UINT16_MAX : (uint16_t)latency_ms;
    dcf_control.gate = gate_rad;
  }
}

void gvf_dcf_pprz_current_config(struct gvf_dcf_config *config)
{
  gvf_dcf_config_default(config);
  (void)gvf_dcf_get_config(&gvf_dcf_pprz_state, config);
}

/* Hand a changed configuration to the library; on refusal report it and keep the previous one. */
static void apply_config(const struct gvf_dcf_config *config, const char *what)
{
  gvf_dcf_status status = gvf_dcf_set_config(&gvf_dcf_pprz_state, config);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_refuse_setting(what, status);
  }
  gvf_dcf_pprz_settings_from_config();
}

/* A setting in ms as the library takes it: negative or NaN becomes a value the library refuses. */
static uint32_t to_ms(float ms)
{
  return (ms >= 0.f && ms < 4.0e9f) ? (uint32_t)(ms + 0.5f) : UINT32_MAX;
}

void gvf_dcf_pprz_follow_gvf_module(void)
{
#if GVF_DCF_FOLLOWS_GVF_MODULE
  static float refused_ke, refused_kn;
  static int8_t refused_s;
  static bool refused;
  struct gvf_dcf_config config;
  gvf_dcf_status status;

  gvf_dcf_pprz_current_config(&config);
  if (config.gain_ke == gvf_ellipse_par.ke && config.gain_kn == gvf_ellipse_par.kn &&
      config.direction == gvf_control.s) {
    return;
  }
  if (refused && gvf_dcf_pprz_same_float(refused_ke, gvf_ellipse_par.ke) &&
      gvf_dcf_pprz_same_float(refused_kn, gvf_ellipse_par.kn) && refused_s == gvf_control.s) {
    return;
  }
  config.gain_ke = gvf_ellipse_par.ke;
  config.gain_kn = gvf_ellipse_par.kn;
  config.direction = gvf_control.s;
  status = gvf_dcf_set_config(&gvf_dcf_pprz_state, &config);
  refused = status != GVF_DCF_STATUS_OK;
  if (refused) {
    refused_ke = gvf_ellipse_par.ke;
    refused_kn = gvf_ellipse_par.kn;
    refused_s = gvf_control.s;
    gvf_dcf_pprz_refuse_setting("GVF module gains", status);
  }
  gvf_dcf_pprz_settings_from_config();
#endif
}

/* ---------------------------------------------------------------- the handlers, one per setting */

void gvf_dcf_pprz_SetK(float k)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  config.gain_k = k;
  apply_config(&config, "setting k");
}

void gvf_dcf_pprz_SetRadius(float radius)
{
  if (gvf_dcf_pprz_shape() == GVF_DCF_SHAPE_CIRCLE) {
    struct gvf_dcf_config config;
    gvf_dcf_pprz_current_config(&config);
    config.radius_m = radius;
    apply_config(&config, "setting radius");
  } else if (radius >= 1.f && radius <= (float)GVF_DCF_MAX_RADIUS_M) {
    /* an ellipse flies: kept for the circle (the library checks it when the circle flies again) */
    circle_radius_m = radius;
    gvf_dcf_pprz_settings_from_config();
  } else {
    gvf_dcf_pprz_refuse_setting("setting radius", GVF_DCF_STATUS_INVALID_CONFIG);
    gvf_dcf_pprz_settings_from_config();
  }
}

void gvf_dcf_pprz_SetTimeout(float timeout)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  config.timeout_ms = to_ms(timeout);
  apply_config(&config, "setting timeout");
}

void gvf_dcf_pprz_SetBroadtime(float broadtime)
{
  /* the glue's own setting (the library does not send): kept here */
  if (broadtime >= 0.f && broadtime <= (float)UINT16_MAX) {
    dcf_control.broadtime = (uint16_t)(broadtime + 0.5f);
  } else {
    gvf_dcf_pprz_refuse_setting("setting broadtime", GVF_DCF_STATUS_INVALID_CONFIG);
  }
}

void gvf_dcf_pprz_SetKe(float ke)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  config.gain_ke = ke;
  apply_config(&config, "setting ke");
}

void gvf_dcf_pprz_SetKn(float kn)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  config.gain_kn = kn;
  apply_config(&config, "setting kn");
}

void gvf_dcf_pprz_SetS(float s)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  /* anything but +-1 (0, NaN) is handed over as 0, which the library refuses */
  config.direction = (s > 0.5f && s < 1.5f) ? 1 : ((s < -0.5f && s > -1.5f) ? -1 : 0);
  apply_config(&config, "setting s");
}

void gvf_dcf_pprz_SetWindSource(float source)
{
  if (source > -0.5f && source < 2.5f) {
    dcf_control.wind_source = (uint8_t)(source + 0.5f);
    gvf_dcf_pprz_wind_restart(); /* hand the new source's wind over at the next tick */
  } else {
    gvf_dcf_pprz_refuse_setting("setting wind source", GVF_DCF_STATUS_INVALID_CONFIG);
  }
}

void gvf_dcf_pprz_SetLatency(float latency)
{
  /* the library refuses a latency above the timeout */
  gvf_dcf_status status = gvf_dcf_set_link(&gvf_dcf_pprz_state, to_ms(latency), dcf_control.gate);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_refuse_setting("setting latency", status);
  }
  gvf_dcf_pprz_settings_from_config();
}

void gvf_dcf_pprz_SetGate(float gate)
{
  gvf_dcf_status status = gvf_dcf_set_link(&gvf_dcf_pprz_state, dcf_control.latency, gate);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz_refuse_setting("setting gate", status);
  }
  gvf_dcf_pprz_settings_from_config();
}
