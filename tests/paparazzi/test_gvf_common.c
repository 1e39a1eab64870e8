/*
 * gvf_dcf Paparazzi glue on both GVF layouts: what it hands to gvf_common, and who flies the roll.
 *
 * Built with -DSTUB_GVF_COMMON=1 and linked with gvf_common_stub.c, in two layouts:
 *   - the older one (tests/paparazzi/include's gvf_common.h): the glue flies the library's roll set
 *     point itself and keeps gvf_c_omega.omega and gvf_c_info (kappa, ori_err) current;
 *   - the one since 2025 (tests/paparazzi/include-gvf2025 first, -DSTUB_GVF_LAYOUT_2025): every tick
 *     goes through gvf_low_level_control_2D, which flies the roll with gvf_c_params.k_roll in AUTO2
 *     and keeps gvf_c_ctrl.omega current in every mode; with -DSTUB_GVF_MODULE=1 (and
 *     gvf_module_stub.c) gvf_classic's ellipse gains are followed there too.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <string.h>

#include "pprz_stub.h"
#include "gvf_dcf_pprz.h"
#include "generated/modules.h"

#if !defined(STUB_GVF_COMMON) || !STUB_GVF_COMMON
#error "build with -DSTUB_GVF_COMMON=1 and gvf_common_stub.c"
#endif

#define PI 3.14159265358979323846
#define NAV_PERIOD_MS 50

#if defined(STUB_GVF_LAYOUT_2025)
extern unsigned stub_low_level_calls;
#define COMMON_OMEGA gvf_c_ctrl.omega
#else
#define COMMON_OMEGA gvf_c_omega.omega
#endif

/* an aircraft off the formation circle, turning: every output is away from zero */
static void place_aircraft(void)
{
  stub_sim_reset(waypoints[WP_CIRCLE].x + 86.0, waypoints[WP_CIRCLE].y + 10.0, PI + 0.3, 15.0);
  stub_ac.pitch = 0.05;
  stub_sim_publish();
}

/* what gvf_common holds after a tick is the tick's output */
static void expect_common_current(float kappa, const char *what)
{
  const struct gvf_dcf_gvf_output *gvf = &gvf_dcf_pprz_last.gvf;
  CHECK_TRUE(fabsf(gvf->omega_rad_s) > 1e-3f, "the tick turns");
  CHECK_NEAR(COMMON_OMEGA, gvf->omega_rad_s, 0.0, what);
  CHECK_NEAR(gvf_c_info.ori_err, gvf->heading_error, 0.0, what);
  CHECK_NEAR(gvf_c_info.kappa, kappa, 1e-9, what);
}

static void formation_tick_hands_over_the_command(void)
{
  float expected_roll;
  place_aircraft();
  h_ctl_roll_setpoint = 9.9f;
  lateral_mode = 0;
#if defined(STUB_GVF_LAYOUT_2025)
  {
    unsigned before = stub_low_level_calls;
    float v = stateGetHorizontalSpeedNorm_f();
    /* a roll gain that makes gvf_common's roll differ from the library's */
    gvf_c_params.k_roll = 0.5f;
    CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
    CHECK_EQ_INT(stub_low_level_calls, before + 1, "one low-level call per tick");
    expected_roll = -0.5f * atanf(gvf_dcf_pprz_last.gvf.omega_rad_s * v / (float)GVF_GRAVITY /
                                  cosf(stateGetNedToBodyEulers_f()->theta));
    BoundAbs(expected_roll, h_ctl_roll_max_setpoint);
    CHECK_NEAR(h_ctl_roll_setpoint, expected_roll, 0.0, "gvf_common flies the roll with its k_roll");
    CHECK_TRUE(fabsf(h_ctl_roll_setpoint - gvf_dcf_pprz_last.gvf.roll_setpoint_rad) > 1e-3f,
               "k_roll changes the roll flown");
    gvf_c_params.k_roll = 1.f;
  }
#else
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  expected_roll = gvf_dcf_pprz_last.gvf.roll_setpoint_rad;
  BoundAbs(expected_roll, h_ctl_roll_max_setpoint);
  CHECK_NEAR(h_ctl_roll_setpoint, expected_roll, 0.0, "the glue flies the library's roll");
#endif
  CHECK_EQ_INT(lateral_mode, LATERAL_MODE_ROLL, "roll mode in AUTO2");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "tick status");
  expect_common_current(-1.f / gvf_dcf_pprz.radius_cmd, "formation tick");
}

static void outside_auto2_the_command_stays_current_and_nothing_flies(void)
{
  float before_omega;
  stub_ap_mode = AP_MODE_AUTO1;
  stub_sim_advance(2000);
  h_ctl_roll_setpoint = 0.123f;
  before_omega = COMMON_OMEGA;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_NEAR(h_ctl_roll_setpoint, 0.123f, 0.0, "AUTO1: the roll is not touched");
  CHECK_TRUE(COMMON_OMEGA != before_omega, "AUTO1: the command still moves with the aircraft");
  expect_common_current(-1.f / gvf_dcf_pprz.radius_cmd, "formation tick in AUTO1");
  stub_ap_mode = AP_MODE_AUTO2;
}

/* the tracker's parameters as the glue builds them from the library's configuration */
static void reference_params(struct gvf_dcf_gvf_params *params)
{
  struct gvf_dcf_config config;
  gvf_dcf_config_default(&config);
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  gvf_dcf_gvf_params_default(params);
  params->gain_ke = config.gain_ke;
  params->gain_kn = config.gain_kn;
  params->direction = config.direction;
  params->roll_max_rad = config.roll_max_rad;
}

static void standby_orbits_hand_over_the_command(void)
{
  struct gvf_dcf_gvf_params params;
  struct gvf_dcf_vehicle vehicle;
  struct gvf_dcf_gvf_output out;
  struct gvf_dcf_ellipse ellipse;

  place_aircraft();
  reference_params(&params);
  stub_reference_vehicle(&vehicle);
  gvf_dcf_gvf_output_init(&out);
  CHECK_EQ_INT(gvf_dcf_gvf_circle(&params, waypoints[WP_STDBY].x, waypoints[WP_STDBY].y, 60.f, &vehicle, &out),
               GVF_DCF_STATUS_OK, "reference circle");
  CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
  CHECK_NEAR(COMMON_OMEGA, out.omega_rad_s, 0.0, "standby circle's omega");
  CHECK_NEAR(gvf_c_info.ori_err, out.heading_error, 0.0, "standby circle's orientation error");
  CHECK_NEAR(gvf_c_info.kappa, -1.f / 60.f, 1e-9, "standby circle's curvature");

  gvf_dcf_ellipse_init(&ellipse);
  ellipse.center_east_m = waypoints[WP_STDBY].x;
  ellipse.center_north_m = waypoints[WP_STDBY].y;
  ellipse.a_m = 100.f;
  ellipse.b_m = 60.f;
  ellipse.alpha_rad = 0.5f;
  CHECK_EQ_INT(gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &out), GVF_DCF_STATUS_OK, "reference ellipse");
  CHECK_TRUE(gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, 0.5f), "ellipse keeps running");
  CHECK_NEAR(COMMON_OMEGA, out.omega_rad_s, 0.0, "standby ellipse's omega");
  CHECK_NEAR(gvf_c_info.kappa, 0.f, 0.0, "an ellipse's curvature is left at 0");
}

#if defined(STUB_GVF_LAYOUT_2025) && STUB_GVF_MODULE
static void follows_gvf_classic(void)
{
  struct gvf_dcf_config config;
  gvf_ellipse_par.ke = 1.5f;
  gvf_ellipse_par.kn = 0.7f;
  gvf_control.s = -1;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  gvf_dcf_config_default(&config);
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.gain_ke, 1.5f, 0.0, "gvf_classic's ke flown");
  CHECK_NEAR(config.gain_kn, 0.7f, 0.0, "gvf_classic's kn flown");
  CHECK_EQ_INT(config.direction, -1, "gvf_classic's direction flown");
}
#endif

int main(void)
{
  stub_start_example();
#if defined(STUB_GVF_LAYOUT_2025)
  printf("layout: gvf_common with the low-level control\n");
#else
  printf("layout: gvf_common without the low-level control\n");
#endif
  formation_tick_hands_over_the_command();
  outside_auto2_the_command_stays_current_and_nothing_flies();
  standby_orbits_hand_over_the_command();
#if defined(STUB_GVF_LAYOUT_2025) && STUB_GVF_MODULE
  follows_gvf_classic();
#endif
  return check_summary("test_gvf_common");
}
