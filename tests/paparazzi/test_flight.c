/*
 * gvf_dcf Paparazzi glue: the flight-plan function flown for minutes of simulated time against the
 * simulated aircraft of pprz_stub.c, with two neighbours' phases injected as real pprzlink v2
 * DCF_THETA frames. Aircraft 2 of the paper's path 1-2-3 (neighbours 1 and 3, desired angles 0),
 * airframe defaults (r = 80 m, k = 10, ke = kn = 1, s = +1, timeout 1500 ms, broadtime 200 ms).
 * Built with -DAC_ID=2 -DPERIODIC_TELEMETRY=1, once per GVF message: -DSTUB_PPRZLINK_GVF_FIELDS=10
 * (pprzlink 2025) and =5 (older pprzlink); no GVF module linked (the airframe's DCF_KE/KN/S fly).
 *
 * Prints every DCF_THETA frame it sends during the formation segment as "TX <ms> <hex>" and the
 * segment as "WINDOW <start> <end>", and the GVF messages of the telemetry check as "GVF <ms> <hex>",
 * which tests/paparazzi_glue.rs decodes independently.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <string.h>

#include "pprz_stub.h"
#include "gvf_dcf_pprz.h"

#define PI 3.14159265358979323846
/* the GVF ellipse's rotation is in radians (gvf_ellipse_wp, the GVF telemetry) */
#define ALPHA_30_DEG 0.52359878f
#define NAV_PERIOD_MS 50
#define V_MPS 15.0
#define R_M 80.0
#define SENTINEL_ROLL 9.9f
#define SENTINEL_LATERAL LATERAL_MODE_COURSE

#define T_AUTO2_START 10000u
#define T_NEI3_SILENT 150000u
#define T_AUTO2_END 190000u
#define T_END 200000u

static const uint8_t NEI[2] = {1, 3};

/* the virtual neighbours fly the nominal circle perfectly, clockwise: theta = theta0 - (v / r) t */
static double neighbour_theta(double t_s)
{
  double th = 2.0 - V_MPS / R_M * t_s;
  return atan2(sin(th), cos(th));
}

static double wrap(double a)
{
  while (a > PI) {
    a -= 2.0 * PI;
  }
  while (a <= -PI) {
    a += 2.0 * PI;
  }
  return a;
}

/* a mirror of the module's library state, fed the same registrations and phases */
static struct gvf_dcf_state mirror;
static uint32_t last_rx[2];
static float last_theta[2];
static bool has_rx[2];

static void inject_theta(unsigned n, float theta)
{
  uint8_t frame[16];
  size_t len = stub_frame_theta(frame, sizeof(frame), NEI[n], AC_ID, theta);
  CHECK_EQ_INT(stub_datalink_receive(frame, len), 1, "DCF_THETA dispatched");
  gvf_dcf_receive_phase(&mirror, NEI[n], theta, stub_time_ms);
  last_rx[n] = stub_time_ms;
  last_theta[n] = theta;
  has_rx[n] = true;
}

static void register_neighbours(void)
{
  uint8_t frame[16];
  unsigned n;
  struct gvf_dcf_config config;
  size_t len;
  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  for (n = 0; n < 2; n++) {
    len = stub_frame_reg_table(frame, sizeof(frame), 0, AC_ID, NEI[n], 0);
    CHECK_EQ_INT(stub_datalink_receive(frame, len), 1, "DCF_REG_TABLE dispatched");
  }
  /* a third neighbour breaks r - pi k N >= 1 (80 - 30 pi < 0): refused and reported */
  len = stub_frame_reg_table(frame, sizeof(frame), 0, AC_ID, 4, 0);
  CHECK_EQ_INT(stub_datalink_receive(frame, len), 1, "DCF_REG_TABLE dispatched");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_registrations, 1, "third neighbour refused");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_CONFINEMENT, "refused for confinement");
  CHECK_TRUE(strstr(stub_info_last, "GVF_DCF_STATUS_CONFINEMENT") != NULL, "refusal reported by INFO_MSG");

  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_EQ_INT(gvf_dcf_init(&mirror, AC_ID, &config), GVF_DCF_STATUS_OK, "mirror init");
  for (n = 0; n < 2; n++) {
    CHECK_EQ_INT(gvf_dcf_register_neighbor(&mirror, NEI[n], 0.f), GVF_DCF_STATUS_OK, "mirror register");
  }
}

/* what the glue must hand the library this tick */
static void reference_input(struct gvf_dcf_tick_input *in)
{
  CHECK_EQ_INT(gvf_dcf_tick_input_init(in), GVF_DCF_STATUS_OK, "tick_input_init");
  in->vehicle.position_east_m = stub_state_pos_enu.x;
  in->vehicle.position_north_m = stub_state_pos_enu.y;
  in->vehicle.velocity_east_mps = stub_state_speed_enu.x;
  in->vehicle.velocity_north_mps = stub_state_speed_enu.y;
  in->vehicle.pitch_rad = stub_state_eulers.theta;
  in->center_east_m = waypoints[WP_CIRCLE].x;
  in->center_north_m = waypoints[WP_CIRCLE].y;
  in->now_ms = stub_time_ms;
}

/* DCF telemetry against what the injected phases imply */
static double check_dcf_telemetry(void)
{
  unsigned n;
  double max_err = 0.0;
  double theta_i = atan2((double)stub_state_pos_enu.y - waypoints[WP_CIRCLE].y,
                         (double)stub_state_pos_enu.x - waypoints[WP_CIRCLE].x);
  double v = hypot(stub_state_speed_enu.x, stub_state_speed_enu.y);
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_DCF), "DCF registered");
  CHECK_EQ_INT(stub_dcf_nb_table, 16, "DCF table size");
  CHECK_EQ_INT(stub_dcf_nb_errors, 4, "DCF errors size");
  for (n = 0; n < 2; n++) {
    uint32_t age = stub_time_ms - last_rx[n];
    int16_t *row = &stub_dcf_table[4 * n];
    CHECK_EQ_INT(row[0], NEI[n], "DCF slot id");
    CHECK_EQ_INT(row[2], 0, "DCF slot sigma");
    CHECK_EQ_INT(row[3], age > 32767u ? 32767 : (int)age, "DCF slot age");
    CHECK_EQ_INT(row[1], (int)lround(last_theta[n] * 1800.0 / PI), "DCF slot theta");
    if (age <= 1500u) {
      /* phase predicted forward at the nominal rate -s v / r */
      double predicted = last_theta[n] - v / R_M * (age / 1000.0);
      double e = wrap(wrap(theta_i - predicted) - 0.0);
      CHECK_NEAR(stub_dcf_errors[n], e * 1800.0 / PI, 3.0, "DCF error of a fresh neighbour [decideg]");
      if (fabs(e) > max_err) {
        max_err = fabs(e);
      }
    } else {
      CHECK_EQ_INT(stub_dcf_errors[n], 0, "DCF error of a stale neighbour");
    }
  }
  for (n = 2; n < 4; n++) {
    CHECK_EQ_INT(stub_dcf_table[4 * n], -1, "DCF free slot");
    CHECK_EQ_INT(stub_dcf_errors[n], 0, "DCF free slot error");
  }
  return max_err;
}

static void formation_segment(void)
{
  unsigned tx_in_window = 0;
  unsigned per_receiver[2] = {0, 0};
  uint32_t last_tx[2] = {0, 0};
  double initial_err = -1.0, converged_err = 0.0, worst_radius_dev = 0.0;
  bool saw_stale = false;

  printf("WINDOW %u %u\n", T_AUTO2_START, T_AUTO2_END);
  stub_print_frames = true;
  while (stub_time_ms < T_END) {
    bool auto2 = stub_time_ms >= T_AUTO2_START && stub_time_ms < T_AUTO2_END;
    unsigned tx_before = stub_theta_tx_count;
    unsigned i;
    struct gvf_dcf_tick_input in;
    struct gvf_dcf_tick_output ref;
    gvf_dcf_status ref_status;

    stub_ap_mode = auto2 ? AP_MODE_AUTO2 : AP_MODE_AUTO1;
    /* the neighbours' phases: 1 at every 200 ms, 3 at every 200 ms + 100 until it falls silent */
    if (stub_time_ms % 200u == 0u) {
      inject_theta(0, (float)neighbour_theta(stub_time_ms / 1000.0));
    }
    if (stub_time_ms % 200u == 100u && stub_time_ms < T_NEI3_SILENT) {
      inject_theta(1, (float)neighbour_theta(stub_time_ms / 1000.0));
    }

    h_ctl_roll_setpoint = SENTINEL_ROLL;
    lateral_mode = SENTINEL_LATERAL;
    reference_input(&in);
    CHECK_EQ_INT(gvf_dcf_tick_output_init(&ref), GVF_DCF_STATUS_OK, "tick_output_init");
    ref_status = gvf_dcf_step(&mirror, &in, &ref);
    CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
    CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "tick status");
    CHECK_EQ_INT(ref_status, GVF_DCF_STATUS_OK, "reference tick status");

    if (auto2) {
      float roll = ref.gvf.roll_setpoint_rad;
      BoundAbs(roll, h_ctl_roll_max_setpoint);
      CHECK_EQ_INT(lateral_mode, LATERAL_MODE_ROLL, "AUTO2 sets lateral_mode");
      CHECK_NEAR(h_ctl_roll_setpoint, roll, 0.0, "AUTO2 roll set point = library output, bounded");
      CHECK_TRUE(fabsf(h_ctl_roll_setpoint) <= h_ctl_roll_max_setpoint, "roll within h_ctl_roll_max_setpoint");
      CHECK_NEAR(dcf_control.theta, ref.theta_rad, 0.0, "theta of the tick");
    } else {
      CHECK_NEAR(h_ctl_roll_setpoint, SENTINEL_ROLL, 0.0, "roll untouched outside AUTO2");
      CHECK_EQ_INT(lateral_mode, SENTINEL_LATERAL, "lateral_mode untouched outside AUTO2");
      CHECK_EQ_INT(stub_theta_tx_count, tx_before, "no DCF_THETA outside AUTO2");
    }

    for (i = tx_before; i < stub_theta_tx_count; i++) {
      struct stub_theta_tx *tx = &stub_theta_tx[i];
      unsigned n = tx->receiver == NEI[0] ? 0 : 1;
      CHECK_TRUE(tx->receiver == NEI[0] || tx->receiver == NEI[1], "DCF_THETA to a neighbour");
      CHECK_EQ_INT(tx->sender, AC_ID, "DCF_THETA sender");
      CHECK_EQ_INT(tx->component, 0, "DCF_THETA component");
      CHECK_NEAR(tx->theta, dcf_control.theta, 0.0, "DCF_THETA carries this tick's theta");
      if (per_receiver[n] == 0) {
        CHECK_EQ_INT(tx->t_ms, T_AUTO2_START, "first DCF_THETA on entering AUTO2");
      } else {
        CHECK_EQ_INT(tx->t_ms - last_tx[n], 200, "DCF_THETA every broadtime");
      }
      last_tx[n] = tx->t_ms;
      per_receiver[n]++;
      tx_in_window++;
    }

    if (auto2 && has_rx[0] && has_rx[1]) {
      double err = check_dcf_telemetry();
      if (initial_err < 0.0) {
        initial_err = err;
      }
      if (stub_time_ms >= 140000u && stub_time_ms < T_NEI3_SILENT) {
        double dist = hypot(stub_ac.body.east_m - waypoints[WP_CIRCLE].x, stub_ac.body.north_m - waypoints[WP_CIRCLE].y);
        if (err > converged_err) {
          converged_err = err;
        }
        if (fabs(dist - R_M) > worst_radius_dev) {
          worst_radius_dev = fabs(dist - R_M);
        }
      }
      if (stub_time_ms >= T_NEI3_SILENT) {
        uint32_t age3 = stub_time_ms - last_rx[1];
        CHECK_EQ_INT(gvf_dcf_pprz_last.fresh_count, age3 <= 1500u ? 2 : 1, "stale neighbour left out");
        saw_stale = saw_stale || age3 > 1500u;
      } else {
        CHECK_EQ_INT(gvf_dcf_pprz_last.fresh_count, 2, "both neighbours fresh");
      }
    }
    stub_sim_advance(NAV_PERIOD_MS);
  }
  stub_print_frames = false;

  printf("formation: initial error %.1f deg, converged error %.2f deg, radius deviation %.2f m\n",
         initial_err * 180.0 / PI, converged_err * 180.0 / PI, worst_radius_dev);
  CHECK_TRUE(initial_err > 20.0 * PI / 180.0, "the formation starts far from its desired angles");
  CHECK_TRUE(converged_err < 1.0 * PI / 180.0, "the formation converges (error below 1 degree)");
  CHECK_TRUE(worst_radius_dev < 3.0, "on the circle after convergence");
  CHECK_TRUE(saw_stale, "neighbour 3 went stale");
  CHECK_EQ_INT(per_receiver[0], (T_AUTO2_END - T_AUTO2_START) / 200u, "DCF_THETA count to neighbour 1");
  CHECK_EQ_INT(per_receiver[1], (T_AUTO2_END - T_AUTO2_START) / 200u, "DCF_THETA count to neighbour 3");
  CHECK_EQ_INT(tx_in_window, stub_theta_tx_count, "every DCF_THETA inside AUTO2");
  /* after 40 s of silence neighbour 3's age saturates */
  CHECK_EQ_INT(stub_dcf_table[7], 32767, "age saturates at int16");
}

static void failure_modes(void)
{
  uint16_t failures = gvf_dcf_pprz.step_failures;
  stub_ap_mode = AP_MODE_AUTO2;

  /* a NaN from the state: nothing written, previous command kept */
  h_ctl_roll_setpoint = SENTINEL_ROLL;
  lateral_mode = SENTINEL_LATERAL;
  stub_state_pos_enu.x = NAN;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_NOT_FINITE, "NaN position refused");
  CHECK_EQ_INT(gvf_dcf_pprz.step_failures, failures + 1, "failure counted");
  CHECK_NEAR(h_ctl_roll_setpoint, SENTINEL_ROLL, 0.0, "roll kept on failure");
  CHECK_EQ_INT(lateral_mode, SENTINEL_LATERAL, "lateral_mode kept on failure");

  /* at the centre: degenerate, the safe command (wings level) is flown */
  stub_state_pos_enu.x = waypoints[WP_CIRCLE].x;
  stub_state_pos_enu.y = waypoints[WP_CIRCLE].y;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_DEGENERATE, "degenerate at the centre");
  CHECK_NEAR(h_ctl_roll_setpoint, 0.0, 0.0, "wings level at the centre");
  CHECK_EQ_INT(lateral_mode, LATERAL_MODE_ROLL, "lateral_mode set");
  stub_sim_publish();
}

static void standby_orbits(void)
{
  uint32_t t0 = stub_time_ms;
  double worst = 0.0, phi = 0.0;
  stub_ap_mode = AP_MODE_AUTO2;
  while (stub_time_ms - t0 < 90000u) {
    lateral_mode = SENTINEL_LATERAL;
    CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
    CHECK_EQ_INT(lateral_mode, LATERAL_MODE_ROLL, "circle flies in AUTO2");
    if (stub_time_ms - t0 > 70000u) {
      double d = hypot(stub_ac.body.east_m - waypoints[WP_STDBY].x, stub_ac.body.north_m - waypoints[WP_STDBY].y);
      if (fabs(d - 60.0) > worst) {
        worst = fabs(d - 60.0);
      }
    }
    stub_sim_advance(NAV_PERIOD_MS);
  }
  printf("standby circle: radius deviation %.2f m\n", worst);
  CHECK_TRUE(worst < 3.0, "standby circle converges to 60 m");

  /* outside AUTO2 the standby functions write nothing either */
  stub_ap_mode = AP_MODE_AUTO1;
  h_ctl_roll_setpoint = SENTINEL_ROLL;
  lateral_mode = SENTINEL_LATERAL;
  gvf_dcf_circle_wp(WP_STDBY, 60.f);
  gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, ALPHA_30_DEG);
  CHECK_NEAR(h_ctl_roll_setpoint, SENTINEL_ROLL, 0.0, "standby roll untouched outside AUTO2");
  CHECK_EQ_INT(lateral_mode, SENTINEL_LATERAL, "standby lateral_mode untouched outside AUTO2");

  /* ellipse a = 100, b = 60 rotated 30 degrees clockwise */
  stub_ap_mode = AP_MODE_AUTO2;
  t0 = stub_time_ms;
  while (stub_time_ms - t0 < 150000u) {
    CHECK_TRUE(gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, ALPHA_30_DEG), "ellipse keeps running");
    if (stub_time_ms - t0 > 120000u) {
      double dx = stub_ac.body.east_m - waypoints[WP_STDBY].x, dy = stub_ac.body.north_m - waypoints[WP_STDBY].y;
      double c = cos(30.0 * PI / 180.0), s = sin(30.0 * PI / 180.0);
      double xe = dx * c - dy * s, ye = dx * s + dy * c;
      double p = xe * xe / (100.0 * 100.0) + ye * ye / (60.0 * 60.0) - 1.0;
      if (fabs(p) > phi) {
        phi = fabs(p);
      }
    }
    stub_sim_advance(NAV_PERIOD_MS);
  }
  printf("standby ellipse: worst level-set error %.3f\n", phi);
  CHECK_TRUE(phi < 0.1, "standby ellipse converges");

  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_GVF), "GVF registered");
  CHECK_EQ_INT(stub_gvf.fields, STUB_PPRZLINK_GVF_FIELDS, "GVF message of the pprzlink built against");
  CHECK_EQ_INT(stub_gvf.traj, 1, "GVF traj ellipse");
  CHECK_EQ_INT(stub_gvf.s, 1, "GVF s");
  CHECK_NEAR(stub_gvf.ke, 1.0, 0.0, "GVF ke");
  CHECK_EQ_INT(stub_gvf.nb_p, 5, "GVF p size");
  CHECK_NEAR(stub_gvf.p[0], waypoints[WP_STDBY].x, 0.0, "GVF p xc");
  CHECK_NEAR(stub_gvf.p[1], waypoints[WP_STDBY].y, 0.0, "GVF p yc");
  CHECK_NEAR(stub_gvf.p[2], 100.0, 0.0, "GVF p a");
  CHECK_NEAR(stub_gvf.p[3], 60.0, 0.0, "GVF p b");
  CHECK_NEAR(stub_gvf.p[4], ALPHA_30_DEG, 0.0, "GVF p alpha [rad]");
  CHECK_TRUE(fabsf(stub_gvf.error) < 0.1f, "GVF error small on the ellipse");
}

/* the library's GVF parameters as the glue hands them over (airframe defaults, no GVF module) */
static void reference_params(struct gvf_dcf_gvf_params *params)
{
  struct gvf_dcf_config config;
  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_EQ_INT(gvf_dcf_gvf_params_default(params), GVF_DCF_STATUS_OK, "gvf_params_default");
  params->gain_ke = config.gain_ke;
  params->gain_kn = config.gain_kn;
  params->direction = config.direction;
  params->roll_max_rad = config.roll_max_rad;
}

/* sends the GVF telemetry message and checks that it went out carrying `ref` and `p` */
static void expect_gvf(const struct gvf_dcf_gvf_output *ref, const float p[5], const char *what)
{
  unsigned before = stub_gvf_count;
  unsigned i;
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_GVF), "GVF registered");
  CHECK_EQ_INT(stub_gvf_count, before + 1, what);
  if (stub_gvf_count != before + 1) {
    return;
  }
  CHECK_EQ_INT(stub_gvf.fields, STUB_PPRZLINK_GVF_FIELDS, "GVF message of the pprzlink built against");
  CHECK_NEAR(stub_gvf.error, ref->error, 0.0, "GVF error of the flown orbit");
  CHECK_EQ_INT(stub_gvf.traj, 1, "GVF traj ellipse");
  CHECK_EQ_INT(stub_gvf.s, 1, "GVF s (DCF_S)");
  CHECK_NEAR(stub_gvf.ke, 1.0, 0.0, "GVF ke (DCF_KE)");
  CHECK_EQ_INT(stub_gvf.nb_p, 5, "GVF p size");
  for (i = 0; i < 5; i++) {
    CHECK_NEAR(stub_gvf.p[i], p[i], 0.0, "GVF p: xc, yc, a, b, alpha [rad]");
  }
#if STUB_PPRZLINK_GVF_FIELDS == 10
  /* pprzlink 2025: the tracker's terms, as the GVF module sends them */
  CHECK_NEAR(stub_gvf.error_n, ref->heading_error, 0.0, "GVF error_n: heading alignment m x md");
  CHECK_NEAR(stub_gvf.n_norm, ref->n_norm, 0.0, "GVF n_norm");
  CHECK_NEAR(stub_gvf.t_norm, ref->t_norm, 0.0, "GVF t_norm");
  CHECK_NEAR(stub_gvf.omega_d, ref->omega_d_rad_s, 0.0, "GVF omega_d");
  CHECK_NEAR(stub_gvf.omega, ref->omega_rad_s, 0.0, "GVF omega");
  CHECK_TRUE(ref->t_norm > 0.f && ref->omega_rad_s != 0.f, "the reference terms are not trivially zero");
#endif
}

static void expect_gvf_silent(const char *what)
{
  unsigned before = stub_gvf_count;
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_GVF), "GVF registered");
  CHECK_EQ_INT(stub_gvf_count, before, what);
}

/* GVF telemetry: sent only within 200 ms of the last run of one of the module's flight-plan
 * functions, carrying the orbit that function flew */
static void gvf_telemetry(void)
{
  struct gvf_dcf_gvf_params params;
  struct gvf_dcf_vehicle vehicle;
  struct gvf_dcf_ellipse ellipse;
  struct gvf_dcf_gvf_output ref;
  float p[5];
  uint32_t t0;

  CHECK_EQ_INT(gvf_dcf_ellipse_init(&ellipse), GVF_DCF_STATUS_OK, "ellipse_init");
  CHECK_EQ_INT(gvf_dcf_gvf_output_init(&ref), GVF_DCF_STATUS_OK, "gvf_output_init");
  stub_ap_mode = AP_MODE_AUTO2;
  stub_sim_advance(1000);
  expect_gvf_silent("GVF silent 1 s after the module last flew");

  /* the ellipse, and what the library computes for it in this state */
  t0 = stub_time_ms;
  reference_params(&params);
  stub_reference_vehicle(&vehicle);
  ellipse.center_east_m = waypoints[WP_STDBY].x;
  ellipse.center_north_m = waypoints[WP_STDBY].y;
  ellipse.a_m = 100.f;
  ellipse.b_m = 60.f;
  ellipse.alpha_rad = ALPHA_30_DEG;
  CHECK_EQ_INT(gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &ref), GVF_DCF_STATUS_OK, "reference ellipse");
  CHECK_TRUE(gvf_dcf_ellipse_wp(WP_STDBY, 100.f, 60.f, ALPHA_30_DEG), "ellipse keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.last_flown_ms, t0, "last_flown_ms of the ellipse");
  p[0] = waypoints[WP_STDBY].x;
  p[1] = waypoints[WP_STDBY].y;
  p[2] = 100.f;
  p[3] = 60.f;
  p[4] = ALPHA_30_DEG;
  stub_print_gvf = true;
  expect_gvf(&ref, p, "GVF sent right after the ellipse");
  stub_time_ms = t0 + 100u;
  expect_gvf(&ref, p, "GVF sent 100 ms after the ellipse");
  stub_time_ms = t0 + 200u;
  expect_gvf(&ref, p, "GVF sent 200 ms after the ellipse");
  stub_print_gvf = false;
  stub_time_ms = t0 + 201u;
  expect_gvf_silent("GVF silent 201 ms after the ellipse");
  stub_time_ms = t0 + 60000u;
  expect_gvf_silent("GVF silent a minute after the ellipse");

  /* the formation function: the circle of this tick's radius command */
  t0 = stub_time_ms;
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "formation tick");
  CHECK_EQ_INT(gvf_dcf_pprz.last_flown_ms, t0, "last_flown_ms of the formation");
  p[0] = waypoints[WP_CIRCLE].x;
  p[1] = waypoints[WP_CIRCLE].y;
  p[2] = gvf_dcf_pprz.radius_cmd;
  p[3] = gvf_dcf_pprz.radius_cmd;
  p[4] = 0.f;
  stub_time_ms = t0 + 150u;
  expect_gvf(&gvf_dcf_pprz_last.gvf, p, "GVF sent 150 ms after the formation tick");
  stub_time_ms = t0 + 250u;
  expect_gvf_silent("GVF silent 250 ms after the formation tick");

  /* the window across the wrap of the 32-bit millisecond clock (after 49.7 days) */
  stub_time_ms = UINT32_MAX - 49u;
  reference_params(&params);
  stub_reference_vehicle(&vehicle);
  CHECK_EQ_INT(gvf_dcf_gvf_circle(&params, waypoints[WP_STDBY].x, waypoints[WP_STDBY].y, 60.f, &vehicle, &ref),
               GVF_DCF_STATUS_OK, "reference circle");
  CHECK_TRUE(gvf_dcf_circle_wp(WP_STDBY, 60.f), "circle keeps running");
  p[0] = waypoints[WP_STDBY].x;
  p[1] = waypoints[WP_STDBY].y;
  p[2] = 60.f;
  p[3] = 60.f;
  p[4] = 0.f;
  stub_time_ms = 150u;
  expect_gvf(&ref, p, "GVF sent 200 ms after a circle flown before the clock wrapped");
  stub_time_ms = 151u;
  expect_gvf_silent("GVF silent 201 ms after, across the wrap");
  printf("gvf telemetry: %u fields, %u messages\n", stub_gvf.fields, stub_gvf_count);
}

/* The formation on an ellipse (distributed_elliptical): the library's ellipse tick flies the commanded
 * ellipse, the phase sent is the library's, the GVF telemetry shows the commanded ellipse in the GVF
 * module's units, a refused ellipse is reported once and the aircraft keeps its formation, a radius
 * set meanwhile is the circle's, and distributed_circular brings the circle back. */
static void ellipse_formation(void)
{
  const float a = 160.f, b = 80.f;
  struct gvf_dcf_config config;
  struct gvf_dcf_state ref;
  struct gvf_dcf_tick_input input;
  struct gvf_dcf_tick_output out;
  float p[5];
  uint32_t shape = 99, t0;
  unsigned infos;
  uint16_t refused;
  double worst = 0.0;

  stub_ap_mode = AP_MODE_AUTO2;
  infos = stub_info_count;
  t0 = stub_time_ms;
  while (stub_time_ms - t0 < 300000u) {
    CHECK_TRUE(distributed_elliptical(WP_CIRCLE, a, b, ALPHA_30_DEG), "distributed_elliptical keeps running");
    if (stub_time_ms - t0 > 250000u) {
      double dx = stub_ac.body.east_m - waypoints[WP_CIRCLE].x, dy = stub_ac.body.north_m - waypoints[WP_CIRCLE].y;
      double c = cos(ALPHA_30_DEG), s = sin(ALPHA_30_DEG);
      double xe = dx * c - dy * s, ye = dx * s + dy * c;
      double ac = gvf_dcf_pprz.radius_cmd, bc = ac * (b / a);
      double e = xe * xe / (ac * ac) + ye * ye / (bc * bc) - 1.0;
      if (fabs(e) > worst) {
        worst = fabs(e);
      }
    }
    stub_sim_advance(NAV_PERIOD_MS);
  }
  printf("ellipse formation: worst level-set error %.3f over the last 50 s\n", worst);
  CHECK_TRUE(worst < 0.1, "the ellipse formation converges to its commanded ellipse");
  CHECK_EQ_INT(stub_info_count, infos, "no refusal");
  CHECK_EQ_INT(gvf_dcf_get_shape(&gvf_dcf_pprz_state, &shape), GVF_DCF_STATUS_OK, "get_shape");
  CHECK_EQ_INT(shape, GVF_DCF_SHAPE_ELLIPSE, "the state flies the ellipse");
  CHECK_NEAR(dcf_control.radius, R_M, 0.0, "the radius setting stays the circle's");

  /* the phase sent is the library's ellipse phase (share of the perimeter), not the polar angle */
  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.radius_m, a, 0.0, "the ellipse's a is the nominal size");
  CHECK_EQ_INT(gvf_dcf_init(&ref, AC_ID, &config), GVF_DCF_STATUS_OK, "reference init");
  CHECK_EQ_INT(gvf_dcf_set_ellipse(&ref, a, b, ALPHA_30_DEG), GVF_DCF_STATUS_OK, "reference ellipse");
  CHECK_TRUE(distributed_elliptical(WP_CIRCLE, a, b, ALPHA_30_DEG), "distributed_elliptical keeps running");
  gvf_dcf_tick_input_init(&input);
  gvf_dcf_tick_output_init(&out);
  stub_reference_vehicle(&input.vehicle);
  input.center_east_m = waypoints[WP_CIRCLE].x;
  input.center_north_m = waypoints[WP_CIRCLE].y;
  input.now_ms = stub_time_ms;
  CHECK_EQ_INT(gvf_dcf_step_ellipse(&ref, &input, &out), GVF_DCF_STATUS_OK, "reference ellipse tick");
  CHECK_NEAR(dcf_control.theta, out.theta_rad, 0.0, "the phase is the library's ellipse phase");
  {
    double dx = input.vehicle.position_east_m - input.center_east_m;
    double dy = input.vehicle.position_north_m - input.center_north_m;
    printf("ellipse phase %.4f rad, polar angle %.4f rad\n", (double)out.theta_rad, atan2(dy, dx));
  }

  /* GVF telemetry: the commanded ellipse, (a + u, (b/a)(a + u), alpha in rad) */
  p[0] = waypoints[WP_CIRCLE].x;
  p[1] = waypoints[WP_CIRCLE].y;
  p[2] = gvf_dcf_pprz.radius_cmd;
  p[3] = (b / a) * gvf_dcf_pprz.radius_cmd;
  p[4] = ALPHA_30_DEG;
  expect_gvf(&gvf_dcf_pprz_last.gvf, p, "GVF shows the commanded ellipse");

  /* a refused ellipse (b/a = 0.01): reported once, the aircraft keeps the ellipse it flies */
  refused = gvf_dcf_pprz.refused_settings;
  CHECK_TRUE(distributed_elliptical(WP_CIRCLE, 1000.f, 10.f, 0.f), "keeps running");
  CHECK_TRUE(distributed_elliptical(WP_CIRCLE, 1000.f, 10.f, 0.f), "keeps running");
  CHECK_EQ_INT(stub_info_count, infos + 1, "the refused ellipse is reported once");
  CHECK_TRUE(strstr(stub_info_last, "ellipse refused: GVF_DCF_STATUS_INVALID_CONFIG") != NULL, "INFO_MSG says why");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, refused + 1, "counted once");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "still flying");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.radius_m, a, 0.0, "the previous ellipse stays");

  /* the radius set while the ellipse flies is the circle's, flown when the circle comes back */
  gvf_dcf_pprz_SetRadius(90.f);
  CHECK_NEAR(dcf_control.radius, 90.f, 0.0, "radius setting kept for the circle");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.radius_m, a, 0.0, "the ellipse keeps its size");
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_EQ_INT(gvf_dcf_get_shape(&gvf_dcf_pprz_state, &shape), GVF_DCF_STATUS_OK, "get_shape");
  CHECK_EQ_INT(shape, GVF_DCF_SHAPE_CIRCLE, "back on the circle");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.radius_m, 90.f, 0.0, "the circle of the radius setting");
  p[2] = gvf_dcf_pprz.radius_cmd;
  p[3] = gvf_dcf_pprz.radius_cmd;
  p[4] = 0.f;
  expect_gvf(&gvf_dcf_pprz_last.gvf, p, "GVF shows the circle again");
  /* and the ellipse again, tabulated anew */
  CHECK_TRUE(distributed_elliptical(WP_CIRCLE, a, b, ALPHA_30_DEG), "keeps running");
  CHECK_EQ_INT(gvf_dcf_get_shape(&gvf_dcf_pprz_state, &shape), GVF_DCF_STATUS_OK, "get_shape");
  CHECK_EQ_INT(shape, GVF_DCF_SHAPE_ELLIPSE, "the ellipse again");
  CHECK_EQ_INT(stub_info_count, infos + 1, "nothing more reported");
}

/* The wind: DCF_WIND_SOURCE 1 (Paparazzi's state) flies the wind tick with the state's wind (x north,
 * y east), the phase is the library's time share; 2 (the on-board estimate) is not ready before most of
 * a lap, then finds the model's wind from the ground velocity alone; 0 forgets it. The gate keeps a
 * late DCF_THETA out and counts it. */
static void wind_and_link(void)
{
  struct gvf_dcf_config config;
  struct gvf_dcf_state ref;
  struct gvf_dcf_tick_input input;
  struct gvf_dcf_tick_output out;
  struct gvf_dcf_wind wind;
  uint32_t t0, active = 0;
  uint16_t gated;
  unsigned infos = stub_info_count;

  stub_ap_mode = AP_MODE_AUTO2;
  stub_ac.model.wind_east_mps = 4.0;
  stub_ac.model.wind_north_mps = -3.0;
  stub_state_wind_ne.x = -3.f; /* north */
  stub_state_wind_ne.y = 4.f;  /* east */
  stub_state_airspeed = (float)V_MPS;
  gvf_dcf_pprz_SetWindSource(1.f);
  CHECK_EQ_INT(dcf_control.wind_source, 1, "wind source: state");
  t0 = stub_time_ms;
  while (stub_time_ms - t0 < 60000u) {
    CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
    stub_sim_advance(NAV_PERIOD_MS);
  }
  CHECK_TRUE(gvf_dcf_pprz.wind_active, "the wind tick flies");
  CHECK_EQ_INT(gvf_dcf_pprz.step_status, GVF_DCF_STATUS_OK, "wind ticks accepted");
  CHECK_NEAR(gvf_dcf_pprz.wind_east, 4.0, 0.0, "east from the state's y");
  CHECK_NEAR(gvf_dcf_pprz.wind_north, -3.0, 0.0, "north from the state's x");
  /* the phase sent is the library's wind phase, about the circle it tracks */
  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_EQ_INT(gvf_dcf_init(&ref, AC_ID, &config), GVF_DCF_STATUS_OK, "reference init");
  CHECK_EQ_INT(gvf_dcf_set_wind_bound(&ref, 0.5f), GVF_DCF_STATUS_OK, "reference bound");
  gvf_dcf_wind_init(&wind);
  wind.east_mps = 4.f;
  wind.north_mps = -3.f;
  wind.airspeed_mps = (float)V_MPS;
  CHECK_EQ_INT(gvf_dcf_set_wind(&ref, &wind), GVF_DCF_STATUS_OK, "reference wind");
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  gvf_dcf_tick_input_init(&input);
  gvf_dcf_tick_output_init(&out);
  stub_reference_vehicle(&input.vehicle);
  input.center_east_m = waypoints[WP_CIRCLE].x;
  input.center_north_m = waypoints[WP_CIRCLE].y;
  input.now_ms = stub_time_ms;
  CHECK_EQ_INT(gvf_dcf_step_wind(&ref, &input, &out), GVF_DCF_STATUS_OK, "reference wind tick");
  CHECK_NEAR(dcf_control.theta, out.theta_rad, 0.0, "the phase is the library's wind phase");
  {
    double dx = input.vehicle.position_east_m - input.center_east_m;
    double dy = input.vehicle.position_north_m - input.center_north_m;
    printf("wind phase %.4f rad, polar angle %.4f rad\n", (double)out.theta_rad, atan2(dy, dx));
    CHECK_TRUE(fabs(wrap(out.theta_rad - atan2(dy, dx))) > 1e-3, "not the polar angle");
  }

  /* no airspeed sensor: |ground velocity - wind| */
  stub_state_airspeed = 0.f;
  gvf_dcf_pprz_SetWindSource(1.f);
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_NEAR(gvf_dcf_pprz.airspeed, V_MPS, 0.05, "the airspeed from the ground velocity and the wind");
  stub_state_airspeed = (float)V_MPS;

  /* the on-board estimate: not ready at once, then the model's wind */
  gvf_dcf_pprz_SetWindSource(2.f);
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_EQ_INT(gvf_dcf_pprz.wind_status, GVF_DCF_STATUS_NOT_READY, "the estimate waits for a lap");
  CHECK_TRUE(!gvf_dcf_pprz.wind_active, "plain tick until then");
  t0 = stub_time_ms;
  while (stub_time_ms - t0 < 120000u) {
    CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
    stub_sim_advance(NAV_PERIOD_MS);
  }
  printf("on-board wind estimate: %.2f east, %.2f north, airspeed %.2f m/s\n", (double)gvf_dcf_pprz.wind_east,
         (double)gvf_dcf_pprz.wind_north, (double)gvf_dcf_pprz.airspeed);
  CHECK_EQ_INT(gvf_dcf_pprz.wind_status, GVF_DCF_STATUS_OK, "the estimate is ready");
  CHECK_TRUE(gvf_dcf_pprz.wind_active, "the wind tick flies on the estimate");
  CHECK_NEAR(gvf_dcf_pprz.wind_east, 4.0, 0.3, "estimated east");
  CHECK_NEAR(gvf_dcf_pprz.wind_north, -3.0, 0.3, "estimated north");
  CHECK_NEAR(gvf_dcf_pprz.airspeed, V_MPS, 0.3, "estimated airspeed");

  /* the gate: a phase 3 s late (0.49 rad behind) is kept out and counted; the plain glue has it on */
  gated = gvf_dcf_pprz.gated_thetas;
  gvf_dcf_pprz_SetWindSource(0.f);
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "distributed_circular keeps running");
  CHECK_TRUE(!gvf_dcf_pprz.wind_active, "source 0 forgets the wind");
  CHECK_EQ_INT(gvf_dcf_get_wind(&gvf_dcf_pprz_state, &wind, &active), GVF_DCF_STATUS_OK, "get_wind");
  CHECK_EQ_INT(active, 0, "no wind in the library");
  CHECK_NEAR(dcf_control.gate, 0.35, 1e-6, "the default gate");
  inject_theta(0, (float)neighbour_theta(stub_time_ms * 1e-3));
  inject_theta(0, (float)neighbour_theta(stub_time_ms * 1e-3 - 3.0));
  CHECK_EQ_INT(gvf_dcf_pprz.gated_thetas, gated + 1, "the late phase is counted");
  gvf_dcf_pprz_SetGate(0.f);
  CHECK_NEAR(dcf_control.gate, 0.0, 0.0, "gate off");
  inject_theta(0, (float)neighbour_theta(stub_time_ms * 1e-3 - 3.0));
  CHECK_EQ_INT(gvf_dcf_pprz.gated_thetas, gated + 1, "no gate, nothing kept out");
  gvf_dcf_pprz_SetLatency(100.f);
  CHECK_EQ_INT(dcf_control.latency, 100, "latency setting");
  gvf_dcf_pprz_SetLatency(5000.f);
  CHECK_EQ_INT(dcf_control.latency, 100, "a latency above the timeout is refused");
  CHECK_EQ_INT(stub_info_count, infos + 1, "and reported");
  gvf_dcf_pprz_SetWindSource(7.f);
  CHECK_EQ_INT(dcf_control.wind_source, 0, "an unknown source is refused");
  gvf_dcf_pprz_SetLatency(0.f);
  gvf_dcf_pprz_SetGate(0.35f);
  stub_ac.model.wind_east_mps = 0.0;
  stub_ac.model.wind_north_mps = 0.0;
}

int main(void)
{
  waypoints[WP_HOME].x = 0.f;
  waypoints[WP_HOME].y = 0.f;
  waypoints[WP_CIRCLE].x = 30.f;
  waypoints[WP_CIRCLE].y = -20.f;
  waypoints[WP_STDBY].x = -150.f;
  waypoints[WP_STDBY].y = 120.f;

  stub_time_ms = 0;
  gvf_dcf_pprz_init();
  register_neighbours();

  stub_sim_reset(30.0 + R_M, -20.0, PI, V_MPS);
  stub_ac.pitch = 0.05;
  stub_ac.manual_roll = 0.3;
  stub_sim_publish();

  formation_segment();
  failure_modes();
  standby_orbits();
  gvf_telemetry();
  ellipse_formation();
  CHECK_TRUE(distributed_circular(WP_CIRCLE), "back on the circle");
  wind_and_link();
  return check_summary("test_flight");
}
