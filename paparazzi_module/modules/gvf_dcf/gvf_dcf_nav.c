/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_nav.c
 *
 * The gvf_dcf module's flight-plan functions (see gvf_dcf_nav.h). Every navigation tick a formation
 * function reads the state estimate, hands plain values to the library's tick (gvf_dcf_step on
 * circles, gvf_dcf_step_wind with a wind source, gvf_dcf_step_ellipse on ellipses) and flies the
 * command it returns (gvf_dcf_control.c); in AUTO2 it sends its own phase every broadtime ms.
 */

#include "gvf_dcf_nav.h"
#include "gvf_dcf_pprz.h"
#include "gvf_dcf_control.h"
#include "gvf_dcf_telemetry.h"
#include "gvf_dcf_wind.h"

#include "mcu_periph/sys_time.h"
#if defined(ROVER_FIRMWARE)
#include "firmwares/rover/navigation.h"
#else
#include "modules/nav/common_nav.h"
#endif

/* The last ellipse distributed_elliptical() asked for and whether the library refused it (a refusal
 * is reported once per request, not every tick). */
static float ellipse_request[3];
static bool ellipse_requested;
static bool ellipse_refused;
/* the last DCF_THETA broadcast */
static uint32_t last_broadcast_ms;
static bool broadcast_started;

void gvf_dcf_pprz_nav_reset(void)
{
  ellipse_requested = false;
  ellipse_refused = false;
  last_broadcast_ms = 0;
  broadcast_started = false;
}

/* Bitwise equality of three floats (a NaN request compares equal to itself). */
static bool same_request(const float *a, float x, float y, float z)
{
  return gvf_dcf_pprz_same_float(a[0], x) && gvf_dcf_pprz_same_float(a[1], y) &&
         gvf_dcf_pprz_same_float(a[2], z);
}

/* The standby orbits fly the module's ke, kn, s and roll limit. */
static void gvf_params(struct gvf_dcf_gvf_params *params)
{
  struct gvf_dcf_config config;
  gvf_dcf_pprz_current_config(&config);
  gvf_dcf_gvf_params_default(params);
  params->gain_ke = config.gain_ke;
  params->gain_kn = config.gain_kn;
  params->direction = config.direction;
  params->roll_max_rad = config.roll_max_rad;
}

/* The curvature of a circle of radius `radius_m` flown as gvf_classic computes it from the level set's
 * gradient and Hessian (negative whatever the direction) [1/m]. */
static float circle_kappa(float radius_m)
{
  return radius_m > (float)GVF_DCF_EPSILON ? -1.f / radius_m : 0.f;
}

/* One formation tick on the state's shape (whatever the last change the library accepted made it):
 * gvf_dcf_step on circles, gvf_dcf_step_ellipse on ellipses; the GVF telemetry shows the commanded
 * member, an ellipse of semi-axes a + u and (b/a)(a + u) turned by alpha [rad]. */
static void formation_tick(uint8_t wp)
{
  struct gvf_dcf_tick_input input;
  struct gvf_dcf_tick_output output;
  float aspect = 1.f, alpha = 0.f;
  bool on_ellipse = false;
  /* the centre of the orbit flown: the waypoint, or the circle's moved across the wind */
  float shift_east = 0.f, shift_north = 0.f;
  bool windy = false;
  gvf_dcf_status status;

  gvf_dcf_tick_input_init(&input);
  gvf_dcf_tick_output_init(&output);
  gvf_dcf_pprz_follow_gvf_module();
  gvf_dcf_pprz_read_vehicle(&input.vehicle);
  input.center_east_m = WaypointX(wp);
  input.center_north_m = WaypointY(wp);
  input.now_ms = get_sys_time_msec();

  if (gvf_dcf_pprz_shape() == GVF_DCF_SHAPE_ELLIPSE) {
    if (gvf_dcf_pprz.wind_active) {
      /* ellipses fly without the wind: the gate must not predict at the wind tick's rate */
      gvf_dcf_pprz_wind_forget();
    }
    status = gvf_dcf_step_ellipse(&gvf_dcf_pprz_state, &input, &output);
    on_ellipse = true;
    aspect = gvf_dcf_pprz.ellipse_b / gvf_dcf_pprz.ellipse_a;
    alpha = gvf_dcf_pprz.ellipse_alpha;
  } else if (gvf_dcf_pprz_wind_follow(&input.vehicle, input.now_ms)) {
    windy = true;
    status = gvf_dcf_step_wind(&gvf_dcf_pprz_state, &input, &output);
  } else {
    status = gvf_dcf_step(&gvf_dcf_pprz_state, &input, &output);
  }
  gvf_dcf_pprz.step_status = status;
  if (status != GVF_DCF_STATUS_OK && status != GVF_DCF_STATUS_DEGENERATE) {
    /* nothing was written: keep the previous command */
    gvf_dcf_pprz.step_failures++;
    return;
  }

  gvf_dcf_pprz_last = output;
  dcf_control.theta = output.theta_rad;
  gvf_dcf_pprz.radius_cmd = output.radius_command_m;
  if (windy) {
    (void)gvf_dcf_get_wind_center(&gvf_dcf_pprz_state, output.radius_command_m, &shift_east,
                                  &shift_north);
  }
  gvf_dcf_pprz_telemetry_orbit(&output.gvf, input.center_east_m + shift_east,
                               input.center_north_m + shift_north, output.radius_command_m,
                               aspect * output.radius_command_m, alpha);

  /* the curvature of the commanded circle; an ellipse's varies along it, and the library does not
   * export the level set's curvature at the aircraft: 0 there */
  if (gvf_dcf_pprz_fly(&output.gvf, on_ellipse ? 0.f : circle_kappa(output.radius_command_m))) {
    if (!broadcast_started || (uint32_t)(input.now_ms - last_broadcast_ms) >= dcf_control.broadtime) {
      broadcast_started = true;
      last_broadcast_ms = input.now_ms;
      gvf_dcf_pprz_broadcast_theta(output.theta_rad, input.now_ms);
    }
  }
}

bool distributed_circular(uint8_t wp)
{
  if (gvf_dcf_pprz_shape() != GVF_DCF_SHAPE_CIRCLE) {
    /* back from an ellipse: the circle of dcf_control.radius (refused: the ellipse goes on) */
    gvf_dcf_status status = gvf_dcf_set_circle(&gvf_dcf_pprz_state, gvf_dcf_pprz_circle_radius());
    if (status != GVF_DCF_STATUS_OK) {
      gvf_dcf_pprz_refuse_setting("circle", status);
    } else {
      ellipse_requested = false;
    }
    gvf_dcf_pprz_settings_from_config();
  }
  formation_tick(wp);
  return true;
}

bool distributed_elliptical(uint8_t wp, float a, float b, float alpha)
{
  if (gvf_dcf_pprz_shape() != GVF_DCF_SHAPE_ELLIPSE || !ellipse_requested ||
      !same_request(ellipse_request, a, b, alpha)) {
    /* a new ellipse (the flight plan's arguments changed, or it was not flown): tabulate it once */
    bool again = ellipse_requested && ellipse_refused && same_request(ellipse_request, a, b, alpha);
    if (!again) {
      gvf_dcf_status status = gvf_dcf_set_ellipse(&gvf_dcf_pprz_state, a, b, alpha);
      ellipse_request[0] = a;
      ellipse_request[1] = b;
      ellipse_request[2] = alpha;
      ellipse_requested = true;
      ellipse_refused = status != GVF_DCF_STATUS_OK;
      if (ellipse_refused) {
        /* the aircraft keeps the formation it flies */
        gvf_dcf_pprz_refuse_setting("ellipse", status);
      } else {
        gvf_dcf_pprz.ellipse_a = a;
        gvf_dcf_pprz.ellipse_b = b;
        gvf_dcf_pprz.ellipse_alpha = alpha;
      }
      gvf_dcf_pprz_settings_from_config();
    }
  }
  formation_tick(wp);
  return true;
}

bool gvf_dcf_circle_wp(uint8_t wp, float radius)
{
  struct gvf_dcf_gvf_params params;
  struct gvf_dcf_vehicle vehicle;
  struct gvf_dcf_gvf_output output;
  float xc = WaypointX(wp);
  float yc = WaypointY(wp);
  gvf_dcf_status status;

  gvf_dcf_gvf_output_init(&output);
  gvf_dcf_pprz_follow_gvf_module();
  gvf_params(&params);
  gvf_dcf_pprz_read_vehicle(&vehicle);
  status = gvf_dcf_gvf_circle(&params, xc, yc, radius, &vehicle, &output);
  gvf_dcf_pprz.step_status = status;
  if (status != GVF_DCF_STATUS_OK && status != GVF_DCF_STATUS_DEGENERATE) {
    gvf_dcf_pprz.step_failures++;
    return true;
  }
  gvf_dcf_pprz_telemetry_orbit(&output, xc, yc, radius, radius, 0.f);
  (void)gvf_dcf_pprz_fly(&output, circle_kappa(radius));
  return true;
}

bool gvf_dcf_ellipse_wp(uint8_t wp, float a, float b, float alpha)
{
  struct gvf_dcf_gvf_params params;
  struct gvf_dcf_vehicle vehicle;
  struct gvf_dcf_gvf_output output;
  struct gvf_dcf_ellipse ellipse;
  gvf_dcf_status status;

  gvf_dcf_ellipse_init(&ellipse);
  gvf_dcf_gvf_output_init(&output);
  gvf_dcf_pprz_follow_gvf_module();
  gvf_params(&params);
  gvf_dcf_pprz_read_vehicle(&vehicle);
  ellipse.center_east_m = WaypointX(wp);
  ellipse.center_north_m = WaypointY(wp);
  ellipse.a_m = a;
  ellipse.b_m = b;
  ellipse.alpha_rad = alpha;
  status = gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &output);
  gvf_dcf_pprz.step_status = status;
  if (status != GVF_DCF_STATUS_OK && status != GVF_DCF_STATUS_DEGENERATE) {
    gvf_dcf_pprz.step_failures++;
    return true;
  }
  gvf_dcf_pprz_telemetry_orbit(&output, ellipse.center_east_m, ellipse.center_north_m, a, b, alpha);
  /* an ellipse's curvature varies along it: 0, as on the formation's */
  (void)gvf_dcf_pprz_fly(&output, 0.f);
  return true;
}
