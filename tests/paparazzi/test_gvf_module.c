/*
 * gvf_dcf Paparazzi glue with and without Paparazzi's GVF module (gvf_module).
 *
 * The glue reads the GVF module's `gvf_control` and `gvf_ellipse_par` only when the module's headers
 * are among the loaded ones (generated/modules.h); this test declares them weak. Built twice:
 *   -DSTUB_GVF_MODULE=1 and linked with gvf_module_stub.c (the strong definitions the GVF module
 *     makes): every flight-plan function first takes gvf_ellipse_par.ke/.kn and gvf_control.s into
 *     the library's configuration; a set the library refuses is reported once, not every tick;
 *   -DSTUB_GVF_MODULE=0 without it: the weak references stay NULL and the airframe's DCF_KE, DCF_KN
 *     and DCF_S (and later GCS settings) fly, untouched by the flight-plan functions.
 * Both with -DAC_ID=2 -DDCF_KE=2.f -DDCF_KN=3.f -DDCF_S=-1 -DPERIODIC_TELEMETRY=1, so that the
 * airframe values differ from the GVF module's.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <string.h>

#include "pprz_stub.h"
#include "gvf_dcf_pprz.h"
#include "modules/guidance/gvf/trajectories/gvf_ellipse.h"

#ifndef STUB_GVF_MODULE
#error "build with -DSTUB_GVF_MODULE=1 (and gvf_module_stub.c) or -DSTUB_GVF_MODULE=0"
#endif

/* as the glue declares them: defined by gvf_module_stub.c when it is linked, NULL otherwise */
extern gvf_con gvf_control __attribute__((weak));
extern gvf_ell_par gvf_ellipse_par __attribute__((weak));

#define PI 3.14159265358979323846
/* the GVF ellipse's rotation is in radians (gvf_ellipse_wp, the GVF telemetry) */
#define ALPHA_30_DEG 0.52359878f
#define NAV_PERIOD_MS 50
#define AIRFRAME_KE 2.f
#define AIRFRAME_KN 3.f
#define AIRFRAME_S (-1)

struct gains {
  float ke, kn;
  int8_t s;
};

/* a state where the gains and the direction change the roll set point */
static void place_aircraft(void)
{
  stub_sim_reset(waypoints[WP_CIRCLE].x + 86.0, waypoints[WP_CIRCLE].y + 10.0, PI + 0.3, 15.0);
  stub_ac.pitch = 0.02;
  stub_sim_publish();
}

static struct gvf_dcf_config library_config(void)
{
  struct gvf_dcf_config config;
  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  return config;
}

/* the settings and the library both hold `g` */
static void expect_gains(struct gains g, const char *what)
{
  struct gvf_dcf_config config = library_config();
  CHECK_NEAR(dcf_control.ke, g.ke, 0.0, what);
  CHECK_NEAR(dcf_control.kn, g.kn, 0.0, what);
  CHECK_EQ_INT(dcf_control.s, g.s, what);
  CHECK_NEAR(config.gain_ke, g.ke, 0.0, what);
  CHECK_NEAR(config.gain_kn, g.kn, 0.0, what);
  CHECK_EQ_INT(config.direction, g.s, what);
}

/* roll set point the standby circle flies with gains `g`, bounded as the glue bounds it */
static float circle_roll(struct gains g, float radius)
{
  struct gvf_dcf_gvf_params params;
  struct gvf_dcf_vehicle vehicle;
  struct gvf_dcf_gvf_output out;
  float roll;
  CHECK_EQ_INT(gvf_dcf_gvf_params_default(&params), GVF_DCF_STATUS_OK, "gvf_params_default");
  CHECK_EQ_INT(gvf_dcf_gvf_output_init(&out), GVF_DCF_STATUS_OK, "gvf_output_init");
  params.gain_ke = g.ke;
  params.gain_kn = g.kn;
  params.direction = g.s;
  params.roll_max_rad = library_config().roll_max_rad;
  stub_reference_vehicle(&vehicle);
  CHECK_EQ_INT(gvf_dcf_gvf_circle(&params, waypoints[WP_STDBY].x, waypoints[WP_STDBY].y, radius, &vehicle, &out),
               GVF_DCF_STATUS_OK, "reference circle");
  roll = out.roll_setpoint_rad;
  BoundAbs(roll, h_ctl_roll_max_setpoint);
  return roll;
}

/* roll set point of the formation tick with gains `g` (a fresh library state, no neighbours) */
static float formation_roll(struct gains g)
{
  struct gvf_dcf_state mirror;
  struct gvf_dcf_config config = library_config();
  struct gvf_dcf_tick_input in;
  struct gvf_dcf_tick_output out;
  float roll;
  config.gain_ke = g.ke;
  config.gain_kn = g.kn;
  config.direction = g.s;
  CHECK_EQ_INT(gvf_dcf_init(&mirror, AC_ID, &config), GVF_DCF_STATUS_OK, "mirror init");
  CHECK_EQ_INT(gvf_dcf_tick_input_init(&in), GVF_DCF_STATUS_OK, "tick_input_init");
  CHECK_EQ_INT(gvf_dcf_tick_output_init(&out), GVF_DCF_STATUS_OK, "tick_output_init");
  stub_reference_vehicle(&in.vehicle);
  in.center_east_m = waypoints[WP_CIRCLE].x;
  in.center_north_m = waypoints[WP_CIRCLE].y;
  in.now_ms = stub_time_ms;
  CHECK_EQ_INT(gvf_dcf_step(&mirror, &in, &out), GVF_DCF_STATUS_OK, "mirror tick");
  roll = out.gvf.roll_setpoint_rad;
  BoundAbs(roll, h_ctl_roll_max_setpoint);
  return roll;
}

/* flies the formation tick and the standby circle with `expected` and checks the roll set points;
 * `other` is a set of gains that must give a different roll (so that the check can tell them apart) */
static void expect_flown_with(struct gains expected, struct gains other, const char *what)
{
  float roll;
  place_aircraft();
  roll = formation_roll(expected);
  CHECK_TRUE(fabsf(roll - formation_roll(other)) > 1e-3f, "the formation roll depends on the gains");
  h_ctl_roll_setpoint = 9.9f;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "formation tick status");
  CHECK_NEAR(h_ctl_roll_setpoint, roll, 0.0, what);

  roll = circle_roll(expected, 60.f);
  CHECK_TRUE(fabsf(roll - circle_roll(other, 60.f)) > 1e-3f, "the circle roll depends on the gains");
  h_ctl_roll_setpoint = 9.9f;
  CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
  CHECK_NEAR(h_ctl_roll_setpoint, roll, 0.0, what);
}

/* n navigation ticks of each of the three flight-plan functions */
static void fly_ticks(unsigned n)
{
  unsigned i;
  for (i = 0; i < n; i++) {
    CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
    CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
    CHECK_TRUE(gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, ALPHA_30_DEG), "ellipse keeps running");
    stub_sim_advance(NAV_PERIOD_MS);
  }
}

static void expect_gvf_telemetry(struct gains g)
{
  unsigned before = stub_gvf_count;
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_GVF), "GVF registered");
  CHECK_EQ_INT(stub_gvf_count, before + 1, "GVF sent while flying");
  CHECK_EQ_INT(stub_gvf.s, g.s, "GVF s flown");
  CHECK_NEAR(stub_gvf.ke, g.ke, 0.0, "GVF ke flown");
}

static const struct gains airframe = {AIRFRAME_KE, AIRFRAME_KN, AIRFRAME_S};

#if STUB_GVF_MODULE

/* with the GVF module: its gains and direction are flown */
static void follows_the_gvf_module(void)
{
  const struct gains module_init = {1.f, 1.f, 1};
  const struct gains tuned = {1.5f, 0.7f, -1};
  struct gains g;
  unsigned info_before = stub_info_count;

  CHECK_TRUE(&gvf_control != NULL && &gvf_ellipse_par != NULL, "the GVF module is linked");
  /* init builds the airframe configuration; the GVF module is followed from the first tick on */
  expect_gains(airframe, "init: airframe DCF_KE/DCF_KN/DCF_S");

  /* the first tick of each function flies the GVF module's values, already in that tick */
  expect_flown_with(module_init, airframe, "first tick flies the GVF module's gains");
  expect_gains(module_init, "GVF module's gains taken");
  expect_gvf_telemetry(module_init);

  /* tuned in the GVF module (its GCS settings): followed by the circle, the ellipse, the formation */
  gvf_ellipse_par.ke = tuned.ke;
  gvf_ellipse_par.kn = tuned.kn;
  gvf_control.s = tuned.s;
  CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
  expect_gains(tuned, "the circle takes the GVF module's gains");
  gvf_ellipse_par.kn = 2.f;
  CHECK_TRUE(gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, ALPHA_30_DEG), "ellipse keeps running");
  g = tuned;
  g.kn = 2.f;
  expect_gains(g, "the ellipse takes the GVF module's gains");
  gvf_ellipse_par.ke = 0.8f;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  g.ke = 0.8f;
  expect_gains(g, "the formation takes the GVF module's gains");
  expect_flown_with(g, module_init, "flies the tuned gains");
  expect_gvf_telemetry(g);
  /* the ellipse's shape parameters are not the module's business */
  gvf_ellipse_par.a = 300.f;
  gvf_ellipse_par.alpha = 45.f;
  fly_ticks(5);
  expect_gains(g, "shape parameters change nothing");

  /* a DCF GCS setting of a followed gain lasts until the next tick: the GVF module's value wins */
  gvf_dcf_pprz_SetKe(4.f);
  CHECK_NEAR(dcf_control.ke, 4.f, 0.0, "DCF ke setting taken");
  fly_ticks(1);
  expect_gains(g, "the GVF module's ke wins on the next tick");
  CHECK_EQ_INT(stub_info_count, info_before, "nothing refused so far");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 0, "nothing refused so far");
}

/* a set of GVF module values the library refuses: reported once, the previous configuration flies */
static void refusals_are_reported_once(void)
{
  const struct gains kept = {0.8f, 2.f, -1};
  struct gains g;
  uint16_t refused = gvf_dcf_pprz.refused_settings;
  unsigned info = stub_info_count;

  /* s = 0 (neither direction) */
  gvf_control.s = 0;
  fly_ticks(100);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 1, "s = 0 counted once over 300 calls");
  CHECK_EQ_INT(stub_info_count, info + 1, "s = 0 reported once over 300 calls");
  CHECK_TRUE(strstr(stub_info_last, "gvf_dcf: GVF module gains refused: GVF_DCF_STATUS_INVALID_CONFIG") != NULL,
             "INFO_MSG names the GVF module's gains and the status");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_INVALID_CONFIG, "refusal status");
  expect_gains(kept, "the previous configuration stays");
  /* the refused set (s = 0 flown as s = 0 would be a different roll) is not flown */
  g = kept;
  g.s = 1;
  expect_flown_with(kept, g, "the previous configuration flies");

  /* another refused set (ke changed, s still 0): reported once more; ke is not taken alone */
  gvf_ellipse_par.ke = 1.6f;
  fly_ticks(50);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 2, "a new refused set counted once");
  CHECK_EQ_INT(stub_info_count, info + 2, "a new refused set reported once");
  expect_gains(kept, "nothing of a refused set is taken");

  /* gains out of the library's range [0, 100] */
  gvf_control.s = 1;
  gvf_ellipse_par.ke = -1.f;
  fly_ticks(20);
  gvf_ellipse_par.ke = 101.f;
  fly_ticks(20);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 4, "ke -1 and ke 101 counted once each");
  CHECK_EQ_INT(stub_info_count, info + 4, "ke -1 and ke 101 reported once each");
  expect_gains(kept, "out-of-range gains are not taken");

  /* valid again: taken at once, without a report */
  gvf_ellipse_par.ke = 1.2f;
  fly_ticks(1);
  g.ke = 1.2f;
  g.kn = 2.f;
  g.s = 1;
  expect_gains(g, "valid GVF module values taken again");
  CHECK_EQ_INT(stub_info_count, info + 4, "no report for a valid set");

  /* after an accepted set, a refusal is a new one: reported again (once) */
  gvf_ellipse_par.ke = 101.f;
  fly_ticks(20);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 5, "a refusal after an accepted set counted");
  CHECK_EQ_INT(stub_info_count, info + 5, "a refusal after an accepted set reported");
  expect_gains(g, "the accepted set stays");

  /* a NaN gain is refused (NOT_FINITE) and reported once, although NaN != NaN */
  gvf_ellipse_par.ke = 1.2f;
  gvf_ellipse_par.kn = NAN;
  fly_ticks(20);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 6, "a NaN gain counted once");
  CHECK_EQ_INT(stub_info_count, info + 6, "a NaN gain reported once");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_NOT_FINITE, "NaN refusal status");
  expect_gains(g, "the accepted set stays after a NaN");
  gvf_ellipse_par.kn = 2.f;
}

#else

/* without the GVF module: the airframe's values and the module's own GCS settings fly */
static void airframe_gains_without_the_gvf_module(void)
{
  struct gains g = airframe;
  struct gains other = {1.f, 1.f, 1};
  unsigned info = stub_info_count;

  CHECK_TRUE(&gvf_control == NULL && &gvf_ellipse_par == NULL, "the GVF module is not linked");
  expect_gains(airframe, "init: airframe DCF_KE/DCF_KN/DCF_S");
  fly_ticks(100);
  expect_gains(airframe, "the airframe values stay over 300 calls");
  expect_flown_with(airframe, other, "flies the airframe values");
  expect_gvf_telemetry(airframe);

  /* the module's own settings are not overridden by the flight-plan functions */
  gvf_dcf_pprz_SetKe(4.f);
  gvf_dcf_pprz_SetKn(0.5f);
  gvf_dcf_pprz_SetS(1.f);
  g.ke = 4.f;
  g.kn = 0.5f;
  g.s = 1;
  fly_ticks(100);
  expect_gains(g, "GCS settings stay over 300 calls");
  expect_flown_with(g, airframe, "flies the GCS settings");
  expect_gvf_telemetry(g);
  CHECK_EQ_INT(stub_info_count, info, "nothing reported");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 0, "nothing refused");
}

#endif

int main(void)
{
  stub_start_example();
  place_aircraft();
#if STUB_GVF_MODULE
  printf("GVF module: linked\n");
  follows_the_gvf_module();
  refusals_are_reported_once();
#else
  printf("GVF module: not linked\n");
  airframe_gains_without_the_gvf_module();
#endif
  return check_summary("test_gvf_module");
}
