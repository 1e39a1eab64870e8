/*
 * The paper's formation experiment flown through the C ABI: three unicycles at 13 m/s with coordinated
 * turns, circle r = 80 m, k = 10, path graph 1-2-3 with zero desired angles, navigation at 20 Hz,
 * phases exchanged at 2 Hz over a lossy link, random starts up to 160 m from the centre.
 *
 * The aircraft are the simulator's model (sim/model/aircraft_model.h).
 *
 * Checks: with 30 % of messages lost, every inter-vehicle error is within +-10 degrees after 300 s and
 * every aircraft stays inside the confinement disc (plus a 10 m tracking margin) once it has first
 * reached it (inside the disc and within 5 m of its commanded circle); without loss, the steady-state error with phase prediction is clearly smaller than without.
 * The clock starts just before the u32 wrap, so ages are computed across it.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "aircraft_model.h"
#include "check.h"
#include "gvf_dcf.h"

int check_failures = 0;

#define N_AC 3
#define N_EDGES 2
#define PI_D 3.14159265358979323846
#define SIM_DT_S 0.01
#define NAV_EVERY 5       /* 20 Hz navigation */
#define BROADCAST_MS 500u /* 2 Hz exchange */
#define ROLL_TAU_S 0.25
#define AIRSPEED_MPS 13.0
#define DEG (180.0 / PI_D)
/* How far outside the confinement disc an aircraft may swing while it tracks a growing radius. */
#define TRACKING_MARGIN_M 10.0
/* An aircraft this close to its commanded circle is tracking it. */
#define REACHED_TOLERANCE_M 5.0

typedef struct {
  dcf_model_aircraft body; /* the simulator's aircraft model (sim/model/aircraft_model.h) */
  float roll_setpoint;
  float theta_sent;
  float radius_command;
  gvf_dcf_state state;
} aircraft;

typedef struct {
  double settle_time_s;   /* first time after which every error stays within 10 degrees; -1 if never */
  double max_distance_m;  /* largest distance from the centre once tracking inside the disc */
  double disc_m;          /* confinement disc radius */
  double mean_abs_error_deg; /* mean |error| over the last 200 s */
  double final_errors_deg[N_EDGES];
} outcome;

static uint32_t rng_state;
static double uniform(void) {
  rng_state = rng_state * 1664525u + 1013904223u;
  return (double)(rng_state >> 8) / 16777216.0;
}

static double wrap(double a) {
  while (a > PI_D) a -= 2.0 * PI_D;
  while (a <= -PI_D) a += 2.0 * PI_D;
  return a;
}

/* The firmware build (tests/firmware/closed_loop.c) flies fewer seeds and shorter flights: the
 * simulation's double-precision maths is software-emulated on the Cortex-M4F. */
#ifndef CLOSED_LOOP_SEEDS
#define CLOSED_LOOP_SEEDS 5
#endif
#ifndef CLOSED_LOOP_DURATION_S
#define CLOSED_LOOP_DURATION_S 600.0
#endif

static const int edges[N_EDGES][2] = {{0, 1}, {1, 2}}; /* (tail, head): B = [[1, 0], [-1, 1], [0, -1]] */

static outcome fly(uint32_t seed, double loss, int predict, double duration_s) {
  aircraft ac[N_AC];
  outcome result;
  memset(&result, 0, sizeof result);
  rng_state = seed;
  gvf_dcf_config config;
  CHECK_STATUS(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
  config.predict_phase = (uint32_t)predict;
  float disc = 0.0f;
  CHECK_STATUS(gvf_dcf_confinement_radius(&config, 2, &disc), GVF_DCF_STATUS_OK);
  result.disc_m = disc;
  /* Constant airspeed, no wind, the roll following its set point with a 0.25 s lag. */
  const dcf_model_params model = {
      .airspeed_mps = AIRSPEED_MPS,
      .roll_alpha = dcf_model_roll_alpha(ROLL_TAU_S, SIM_DT_S),
      .roll_max_rad = config.roll_max_rad,
      .dt_s = SIM_DT_S,
  };

  for (int i = 0; i < N_AC; i++) {
    double r = 160.0 * sqrt(uniform()), a = 2.0 * PI_D * uniform();
    dcf_model_start(&ac[i].body, r * cos(a), r * sin(a), 2.0 * PI_D * uniform());
    ac[i].roll_setpoint = 0.0f;
    ac[i].theta_sent = 0.0f;
    ac[i].radius_command = config.radius_m;
    CHECK_STATUS(gvf_dcf_init(&ac[i].state, (uint8_t)(i + 1), &config), GVF_DCF_STATUS_OK);
  }
  /* What dcfInitTables.py sends: each end of each edge gets the other end, sigma = B[end][edge] * angle. */
  for (int k = 0; k < N_EDGES; k++) {
    CHECK_STATUS(gvf_dcf_handle_reg_table(&ac[edges[k][0]].state, (uint8_t)(edges[k][0] + 1), (uint8_t)(edges[k][1] + 1), 0),
                 GVF_DCF_STATUS_OK);
    CHECK_STATUS(gvf_dcf_handle_reg_table(&ac[edges[k][1]].state, (uint8_t)(edges[k][1] + 1), (uint8_t)(edges[k][0] + 1), 0),
                 GVF_DCF_STATUS_OK);
  }

  uint32_t now_ms = 4294900000u; /* wraps about 67 s into the flight */
  int entered[N_AC] = {0, 0, 0};
  double last_outside_band_s = 0.0, error_sum = 0.0;
  long error_samples = 0;
  long steps = (long)(duration_s / SIM_DT_S);
  for (long n = 0; n <= steps; n++) {
    double t = n * SIM_DT_S;
    now_ms = 4294900000u + (uint32_t)(n * 10);
    if (n % NAV_EVERY == 0) {
      for (int i = 0; i < N_AC; i++) {
        gvf_dcf_tick_input input;
        CHECK_STATUS(gvf_dcf_tick_input_init(&input), GVF_DCF_STATUS_OK);
        double ve, vn;
        dcf_model_ground_velocity(&ac[i].body, &model, &ve, &vn);
        input.vehicle.position_east_m = (float)ac[i].body.east_m;
        input.vehicle.position_north_m = (float)ac[i].body.north_m;
        input.vehicle.velocity_east_mps = (float)ve;
        input.vehicle.velocity_north_mps = (float)vn;
        input.now_ms = now_ms;
        gvf_dcf_tick_output output;
        CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);
        gvf_dcf_status status = gvf_dcf_step(&ac[i].state, &input, &output);
        CHECK(status == GVF_DCF_STATUS_OK || status == GVF_DCF_STATUS_DEGENERATE, "step: %s",
              gvf_dcf_status_name(status));
        if (status == GVF_DCF_STATUS_OK || status == GVF_DCF_STATUS_DEGENERATE) {
          ac[i].roll_setpoint = output.gvf.roll_setpoint_rad;
          ac[i].theta_sent = output.theta_rad;
          ac[i].radius_command = output.radius_command_m;
          CHECK(fabsf(output.gvf.roll_setpoint_rad) <= config.roll_max_rad, "roll within the limit");
          CHECK(output.radius_command_m <= disc + 1e-3f, "radius command %g inside the disc %g",
                (double)output.radius_command_m, (double)disc);
        }
      }
    }
    /* Each aircraft broadcasts its phase every 500 ms, staggered; each neighbour may lose it. */
    for (int i = 0; i < N_AC; i++) {
      if ((uint32_t)(n * 10) % BROADCAST_MS == (uint32_t)(i * 170) % BROADCAST_MS) {
        for (int k = 0; k < N_EDGES; k++) {
          for (int end = 0; end < 2; end++) {
            if (edges[k][end] == i && uniform() >= loss) {
              int j = edges[k][1 - end];
              CHECK_STATUS(gvf_dcf_receive_phase(&ac[j].state, (uint8_t)(i + 1), ac[i].theta_sent, now_ms),
                           GVF_DCF_STATUS_OK);
            }
          }
        }
      }
    }
    /* Truth: inter-vehicle errors, confinement. */
    double worst = 0.0;
    for (int k = 0; k < N_EDGES; k++) {
      const dcf_model_aircraft *bi = &ac[edges[k][0]].body, *bj = &ac[edges[k][1]].body;
      double ti = atan2(bi->north_m, bi->east_m), tj = atan2(bj->north_m, bj->east_m);
      double e = wrap(ti - tj) * DEG;
      result.final_errors_deg[k] = e;
      if (fabs(e) > worst) worst = fabs(e);
      if (t >= duration_s - 200.0) {
        error_sum += fabs(e);
        error_samples++;
      }
    }
    if (worst > 10.0) last_outside_band_s = t;
    for (int i = 0; i < N_AC; i++) {
      double d = hypot(ac[i].body.east_m, ac[i].body.north_m);
      /* Reached: inside the disc and on its commanded circle, i.e. tracking (a start inside the disc
       * heading outwards first has to turn around, up to two turn diameters further out). */
      if (d <= result.disc_m && fabs(d - ac[i].radius_command) < REACHED_TOLERANCE_M) entered[i] = 1;
      if (entered[i] && d > result.max_distance_m) result.max_distance_m = d;
    }
    for (int i = 0; i < N_AC; i++) dcf_model_advance(&ac[i].body, &model, ac[i].roll_setpoint);
  }
  result.settle_time_s = last_outside_band_s < duration_s - 1.0 ? last_outside_band_s : -1.0;
  result.mean_abs_error_deg = error_samples ? error_sum / (double)error_samples : 0.0;
  return result;
}

int main(void) {
  const uint32_t seeds[] = {1u, 2u, 3u, 42u, 2017u};
  for (unsigned s = 0; s < sizeof seeds / sizeof seeds[0] && s < CLOSED_LOOP_SEEDS; s++) {
    outcome o = fly(seeds[s], 0.30, 1, CLOSED_LOOP_DURATION_S);
    printf("seed %4u, 30%% loss: within +-10 deg from %6.1f s, final errors %+6.2f %+6.2f deg, "
           "max distance %6.1f m (disc %6.1f m)\n",
           (unsigned)seeds[s], o.settle_time_s, o.final_errors_deg[0], o.final_errors_deg[1], o.max_distance_m,
           o.disc_m);
    CHECK(o.settle_time_s >= 0.0 && o.settle_time_s <= 300.0, "seed %u: settled at %.1f s", (unsigned)seeds[s],
          o.settle_time_s);
    CHECK(o.max_distance_m <= o.disc_m + TRACKING_MARGIN_M, "seed %u: %.1f m from the centre, disc %.1f m",
          (unsigned)seeds[s], o.max_distance_m, o.disc_m);
  }

  outcome with = fly(7u, 0.0, 1, CLOSED_LOOP_DURATION_S);
  outcome without = fly(7u, 0.0, 0, CLOSED_LOOP_DURATION_S);
  printf("no loss, steady-state mean |error| over the last 200 s: %.3f deg with phase prediction, "
         "%.3f deg without\n",
         with.mean_abs_error_deg, without.mean_abs_error_deg);
  CHECK(with.mean_abs_error_deg < 0.5 * without.mean_abs_error_deg,
        "prediction %.3f deg vs upstream %.3f deg", with.mean_abs_error_deg, without.mean_abs_error_deg);

  printf("closed_loop: %d failed checks\n", check_failures);
  return check_failures == 0 ? 0 : 1;
}
