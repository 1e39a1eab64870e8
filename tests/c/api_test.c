/*
 * Every status path of the C ABI, from C, against the checked-in header.
 * Built by tests/c_api.rs (host) and by the firmware harness (Cortex-M4F under QEMU).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "gvf_dcf.h"

int check_failures = 0;

/* The layout C sees is part of the ABI: these sizes hold on x86-64 and on the Cortex-M4F. */
_Static_assert(sizeof(gvf_dcf_status) == 4, "status is an int32_t");
_Static_assert(sizeof(gvf_dcf_config) == 36, "config layout");
_Static_assert(sizeof(gvf_dcf_neighbor) == 16, "neighbour slot layout");
_Static_assert(sizeof(gvf_dcf_state) == 48 + 16 * GVF_DCF_MAX_NEIGHBORS, "state layout");
_Static_assert(sizeof(gvf_dcf_vehicle) == 20, "vehicle layout");
_Static_assert(sizeof(gvf_dcf_tick_input) == 32, "tick input layout");
_Static_assert(sizeof(gvf_dcf_gvf_output) == 28, "gvf output layout");
_Static_assert(sizeof(gvf_dcf_tick_output) == 44 + 4 * GVF_DCF_MAX_NEIGHBORS, "tick output layout");
_Static_assert(sizeof(gvf_dcf_neighbor_info) == 16, "neighbour info layout");
_Static_assert(sizeof(gvf_dcf_gvf_params) == 16, "gvf params layout");
_Static_assert(sizeof(gvf_dcf_ellipse) == 20, "ellipse layout");
_Static_assert(GVF_DCF_MAX_NEIGHBORS >= 8, "at least 8 neighbours");

/* Status values are fixed forever. */
_Static_assert(GVF_DCF_STATUS_OK == 0 && GVF_DCF_STATUS_NULL_POINTER == 1 && GVF_DCF_STATUS_NOT_FINITE == 2 &&
                   GVF_DCF_STATUS_OUT_OF_RANGE == 3 && GVF_DCF_STATUS_INVALID_CONFIG == 4 &&
                   GVF_DCF_STATUS_NOT_INITIALIZED == 5 && GVF_DCF_STATUS_INVALID_ID == 6 &&
                   GVF_DCF_STATUS_TABLE_FULL == 7 && GVF_DCF_STATUS_CONFINEMENT == 8 &&
                   GVF_DCF_STATUS_UNKNOWN_NEIGHBOR == 9 && GVF_DCF_STATUS_NOT_ADDRESSED == 10 &&
                   GVF_DCF_STATUS_DEGENERATE == 11 && GVF_DCF_STATUS_EMPTY_SLOT == 12,
               "status values");

static gvf_dcf_config default_config(void) {
  gvf_dcf_config config;
  CHECK_STATUS(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
  return config;
}

static gvf_dcf_tick_input input_at(float east_m, float north_m, float v_east, float v_north) {
  gvf_dcf_tick_input input;
  memset(&input, 0, sizeof input);
  input.vehicle.position_east_m = east_m;
  input.vehicle.position_north_m = north_m;
  input.vehicle.velocity_east_mps = v_east;
  input.vehicle.velocity_north_mps = v_north;
  input.now_ms = 1000;
  return input;
}

/* A byte pattern that no output of the library can equal by accident. */
static void poison(void *p, size_t n) { memset(p, 0xA5, n); }

static int is_poisoned(const void *p, size_t n) {
  const unsigned char *bytes = (const unsigned char *)p;
  for (size_t i = 0; i < n; i++) {
    if (bytes[i] != 0xA5) {
      return 0;
    }
  }
  return 1;
}

static void test_defaults_and_init(void) {
  gvf_dcf_config config = default_config();
  CHECK_CLOSE(config.radius_m, 80.0, 0.0, 0.0);
  CHECK_CLOSE(config.gain_k, 10.0, 0.0, 0.0);
  CHECK(config.direction == 1 && config.timeout_ms == 1500 && config.max_neighbors == 4 && config.predict_phase == 1,
        "defaults");
  CHECK_STATUS(gvf_dcf_config_default(NULL), GVF_DCF_STATUS_NULL_POINTER);

  gvf_dcf_state state;
  poison(&state, sizeof state);
  CHECK_STATUS(gvf_dcf_init(NULL, 1, &config), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_init(&state, 1, NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_init(&state, 0, &config), GVF_DCF_STATUS_INVALID_ID);
  CHECK(is_poisoned(&state, sizeof state), "a refused init writes nothing");

  gvf_dcf_config bad = config;
  bad.radius_m = NAN;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_NOT_FINITE);
  bad = config;
  bad.radius_m = 0.5f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.direction = 0;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.max_neighbors = GVF_DCF_MAX_NEIGHBORS + 1;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.roll_max_rad = 0.0f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.predict_phase = 2;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.gain_k = -1.0f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = config;
  bad.timeout_ms = GVF_DCF_MAX_TIMEOUT_MS + 1;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &bad), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK(is_poisoned(&state, sizeof state), "refused inits write nothing");

  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  gvf_dcf_config read_back;
  CHECK_STATUS(gvf_dcf_get_config(&state, &read_back), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&read_back, &config, sizeof config) == 0, "config reads back");
  CHECK_STATUS(gvf_dcf_get_config(NULL, &read_back), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_get_config(&state, NULL), GVF_DCF_STATUS_NULL_POINTER);
}

static void test_uninitialized_state_is_refused(void) {
  gvf_dcf_state state;
  memset(&state, 0, sizeof state); /* what a C static starts as */
  gvf_dcf_tick_input input = input_at(80.0f, 0.0f, 0.0f, -13.0f);
  gvf_dcf_tick_output output;
  gvf_dcf_config config = default_config();
  uint8_t count = 0;
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.0f, 0), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_set_config(&state, &config), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_clear_neighbors(&state), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_neighbor_count(&state, &count), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 1, 2, 0), GVF_DCF_STATUS_NOT_INITIALIZED);
}

static void test_neighbor_table(void) {
  gvf_dcf_config config = default_config();
  config.gain_k = 1.0f; /* room for 8 neighbours: 80 - 8 pi > 1 */
  config.max_neighbors = 3;
  gvf_dcf_state state;
  CHECK_STATUS(gvf_dcf_init(&state, 5, &config), GVF_DCF_STATUS_OK);

  CHECK_STATUS(gvf_dcf_register_neighbor(NULL, 2, 0.0f), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 0, 0.0f), GVF_DCF_STATUS_INVALID_ID);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 5, 0.0f), GVF_DCF_STATUS_INVALID_ID);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, NAN), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, INFINITY), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 3, -0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 4, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 6, 0.0f), GVF_DCF_STATUS_TABLE_FULL);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 1.0f), GVF_DCF_STATUS_OK); /* an update needs no room */

  uint8_t count = 0;
  CHECK_STATUS(gvf_dcf_neighbor_count(&state, &count), GVF_DCF_STATUS_OK);
  CHECK(count == 3, "count %u", count);
  CHECK_STATUS(gvf_dcf_neighbor_count(&state, NULL), GVF_DCF_STATUS_NULL_POINTER);

  /* Phases. */
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 9, 0.0f, 100), GVF_DCF_STATUS_UNKNOWN_NEIGHBOR);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, NAN, 100), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_receive_phase(NULL, 2, 0.0f, 100), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.25f, 100), GVF_DCF_STATUS_OK);

  gvf_dcf_neighbor_info info;
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 350, &info), GVF_DCF_STATUS_OK);
  CHECK(info.id == 2 && info.has_phase == 1 && info.age_ms == 250, "slot 0: id %u has %u age %u", info.id,
        info.has_phase, (unsigned)info.age_ms);
  CHECK_CLOSE(info.sigma_rad, 1.0, 1e-6, 0.0);
  CHECK_CLOSE(info.theta_rad, 0.25, 1e-6, 0.0);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 1, 350, &info), GVF_DCF_STATUS_OK);
  CHECK(info.id == 3 && info.has_phase == 0 && info.age_ms == UINT32_MAX, "slot 1 never heard");
  poison(&info, sizeof info);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 3, 350, &info), GVF_DCF_STATUS_EMPTY_SLOT);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, GVF_DCF_MAX_NEIGHBORS, 350, &info), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 350, NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK(is_poisoned(&info, sizeof info), "refused reads write nothing");

  /* Configuration changes that the table cannot take. */
  gvf_dcf_config smaller = config;
  smaller.max_neighbors = 2;
  CHECK_STATUS(gvf_dcf_set_config(&state, &smaller), GVF_DCF_STATUS_TABLE_FULL);
  gvf_dcf_config aggressive = config;
  aggressive.gain_k = 10.0f; /* 80 - 3 pi 10 < 0 */
  CHECK_STATUS(gvf_dcf_set_config(&state, &aggressive), GVF_DCF_STATUS_CONFINEMENT);
  gvf_dcf_config read_back;
  CHECK_STATUS(gvf_dcf_get_config(&state, &read_back), GVF_DCF_STATUS_OK);
  CHECK(read_back.gain_k == 1.0f && read_back.max_neighbors == 3, "a refused change keeps the old config");
  CHECK_STATUS(gvf_dcf_set_config(&state, NULL), GVF_DCF_STATUS_NULL_POINTER);

  /* DCF_REG_TABLE semantics. */
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 7, 2, 900), GVF_DCF_STATUS_NOT_ADDRESSED);
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 5, 2, 900), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 350, &info), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(info.sigma_rad, 3.14159265 / 2.0, 1e-6, 0.0);
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 5, 5, 0), GVF_DCF_STATUS_INVALID_ID);
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 5, 0, 0), GVF_DCF_STATUS_OK); /* clear */
  CHECK_STATUS(gvf_dcf_neighbor_count(&state, &count), GVF_DCF_STATUS_OK);
  CHECK(count == 0, "cleared, count %u", count);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.0f, 0), GVF_DCF_STATUS_UNKNOWN_NEIGHBOR);

  /* Confinement on registration: r = 80, k = 10 takes two neighbours, not three. */
  CHECK_STATUS(gvf_dcf_set_config(&state, &aggressive), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 3, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 4, 0.0f), GVF_DCF_STATUS_CONFINEMENT);
  CHECK_STATUS(gvf_dcf_clear_neighbors(&state), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_clear_neighbors(NULL), GVF_DCF_STATUS_NULL_POINTER);

  float disc_m = 0.0f;
  CHECK_STATUS(gvf_dcf_confinement_radius(&aggressive, 2, &disc_m), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(disc_m, 80.0 + 3.14159265 * 10.0 * 2.0, 1e-3, 0.0);
  CHECK_STATUS(gvf_dcf_confinement_radius(&aggressive, GVF_DCF_MAX_NEIGHBORS + 1, &disc_m), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_confinement_radius(NULL, 2, &disc_m), GVF_DCF_STATUS_NULL_POINTER);
}

static void test_step(void) {
  gvf_dcf_config config = default_config();
  gvf_dcf_state state;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  gvf_dcf_tick_output output;

  /* On the circle, flying clockwise (south at the east point): turns right at v / r. */
  gvf_dcf_tick_input input = input_at(80.0f, 0.0f, 0.0f, -13.0f);
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.gvf.omega_rad_s, -13.0 / 80.0, 1e-6, 1e-5);
  CHECK_CLOSE(output.gvf.roll_setpoint_rad, atan(13.0 * 13.0 / (80.0 * 9.806)), 1e-6, 1e-5);
  CHECK_CLOSE(output.radius_command_m, 80.0, 0.0, 0.0);
  CHECK_CLOSE(output.theta_rad, 0.0, 1e-7, 0.0);
  CHECK(output.fresh_count == 0 && output.neighbor_count == 0, "no neighbours");

  /* With a fresh neighbour behind (clockwise, its phase is larger), the aircraft widens its circle. */
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.3f, 1000), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.neighbor_error_rad[0], -0.3, 1e-6, 0.0);
  CHECK_CLOSE(output.radius_command_m, 83.0, 1e-4, 0.0);
  CHECK(output.fresh_count == 1 && output.neighbor_fresh_mask == 0x01, "fresh");

  /* Stale after the timeout: left out. */
  input.now_ms = 1000 + 1501;
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK(output.fresh_count == 0 && output.neighbor_fresh_mask == 0, "stale");
  gvf_dcf_neighbor_info info;
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, input.now_ms, &info), GVF_DCF_STATUS_OK);
  CHECK(info.age_ms == 1501, "stale, age %u", (unsigned)info.age_ms);
  CHECK_CLOSE(output.radius_command_m, 80.0, 0.0, 0.0);

  /* Bad inputs: nothing written. */
  gvf_dcf_tick_output untouched;
  poison(&untouched, sizeof untouched);
  gvf_dcf_tick_input bad = input;
  bad.vehicle.position_east_m = NAN;
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_NOT_FINITE);
  bad = input;
  bad.vehicle.pitch_rad = INFINITY;
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_NOT_FINITE);
  bad = input;
  bad.center_north_m = -INFINITY;
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_NOT_FINITE);
  bad = input;
  bad.vehicle.position_north_m = 2.0e5f;
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_OUT_OF_RANGE);
  bad = input;
  bad.vehicle.velocity_east_mps = 5000.0f;
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_OUT_OF_RANGE);
  bad = input;
  bad.vehicle.pitch_rad = 1.6f; /* beyond the Euler pitch range [-pi/2, pi/2] */
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &untouched), GVF_DCF_STATUS_OUT_OF_RANGE);
  bad.vehicle.pitch_rad = -1.5707964f; /* the range's own end is accepted */
  CHECK_STATUS(gvf_dcf_step(&state, &bad, &output), GVF_DCF_STATUS_OK);
  CHECK(output.gvf.roll_setpoint_rad == 0.7f || output.gvf.roll_setpoint_rad == -0.7f ||
            output.gvf.roll_setpoint_rad == 0.0f,
        "at a vertical pitch the roll is the limit towards the turn (or level), got %g",
        (double)output.gvf.roll_setpoint_rad);
  CHECK_STATUS(gvf_dcf_step(NULL, &input, &untouched), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_step(&state, NULL, &untouched), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_step(&state, &input, NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_step((const gvf_dcf_state *)((const char *)&state + 1), &input, &untouched),
               GVF_DCF_STATUS_NULL_POINTER); /* misaligned */
  CHECK(is_poisoned(&untouched, sizeof untouched), "refused steps write nothing");

  /* At the centre: degenerate, and the safe command (wings level) is written. */
  gvf_dcf_tick_input centre = input_at(0.0f, 0.0f, 13.0f, 0.0f);
  CHECK_STATUS(gvf_dcf_step(&state, &centre, &output), GVF_DCF_STATUS_DEGENERATE);
  CHECK(output.gvf.roll_setpoint_rad == 0.0f && output.gvf.omega_rad_s == 0.0f, "wings level at the centre");
  CHECK_CLOSE(output.gvf.error, -1.0, 1e-6, 0.0);
  /* No ground speed: degenerate too. */
  gvf_dcf_tick_input parked = input_at(80.0f, 0.0f, 0.0f, 0.0f);
  CHECK_STATUS(gvf_dcf_step(&state, &parked, &output), GVF_DCF_STATUS_DEGENERATE);
  CHECK(output.gvf.roll_setpoint_rad == 0.0f, "wings level without speed");
}

/* A state overwritten by hand (against the rules) still gets clear statuses, never a NaN or an
 * unbounded command. */
static void test_corrupted_state(void) {
  gvf_dcf_config config = default_config();
  gvf_dcf_state state;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.1f, 1000), GVF_DCF_STATUS_OK);
  gvf_dcf_tick_input input = input_at(80.0f, 0.0f, 0.0f, -13.0f);
  gvf_dcf_tick_output output;
  poison(&output, sizeof output);

  gvf_dcf_state bad = state;
  bad.config.roll_max_rad = NAN;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_INVALID_CONFIG);
  bad.config.roll_max_rad = 3.0f;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = state;
  bad.config.direction = 7;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_INVALID_CONFIG);
  bad = state;
  bad.config.gain_ke = NAN;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_OUT_OF_RANGE);
  bad = state;
  bad.table.slots[0].theta_rad = INFINITY;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK(is_poisoned(&output, sizeof output), "refused steps on a corrupted state write nothing");

  gvf_dcf_neighbor_info info;
  poison(&info, sizeof info);
  bad = state;
  bad.table.slots[0].sigma_rad = NAN;
  CHECK_STATUS(gvf_dcf_get_neighbor(&bad, 0, 1000, &info), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK(is_poisoned(&info, sizeof info), "a corrupted slot is not reported as valid");
  bad.magic = 0;
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_NOT_INITIALIZED);
}

static void test_plain_gvf(void) {
  gvf_dcf_gvf_params params = {1.0f, 1.0f, -1, 0.7f};
  gvf_dcf_vehicle vehicle = {60.0f, 0.0f, 0.0f, 13.0f, 0.0f};
  gvf_dcf_gvf_output output;
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 60.0f, &vehicle, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.omega_rad_s, 13.0 / 60.0, 1e-6, 1e-5);
  CHECK(output.roll_setpoint_rad < 0.0f, "counter-clockwise is a left turn");
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 0.5f, &vehicle, &output), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, NAN, &vehicle, &output), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_gvf_circle(NULL, 0.0f, 0.0f, 60.0f, &vehicle, &output), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 60.0f, NULL, &output), GVF_DCF_STATUS_NULL_POINTER);
  gvf_dcf_gvf_params bad = params;
  bad.direction = 2;
  CHECK_STATUS(gvf_dcf_gvf_circle(&bad, 0.0f, 0.0f, 60.0f, &vehicle, &output), GVF_DCF_STATUS_INVALID_CONFIG);

  /* Rotated ellipse: a = 120 along east, turned clockwise by 90 degrees, so its tip is 120 m south. */
  gvf_dcf_ellipse ellipse = {0.0f, 0.0f, 120.0f, 60.0f, 1.57079633f};
  gvf_dcf_vehicle tip = {0.0f, -120.0f, 13.0f, 0.0f, 0.0f}; /* east at the south tip: counter-clockwise */
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &tip, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.error, 0.0, 1e-5, 0.0);
  CHECK_CLOSE(output.omega_rad_s, 13.0 / 30.0, 1e-5, 1e-4);
  ellipse.b_m = 0.5f;
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &tip, &output), GVF_DCF_STATUS_INVALID_CONFIG);
  ellipse.b_m = NAN;
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &tip, &output), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, NULL, &tip, &output), GVF_DCF_STATUS_NULL_POINTER);

  float east = 0.0f, north = 0.0f;
  CHECK_STATUS(gvf_dcf_velocity_from_course(13.0f, 1.57079633f, &east, &north), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(east, 13.0, 1e-5, 0.0);
  CHECK_CLOSE(north, 0.0, 1e-5, 0.0);
  CHECK_STATUS(gvf_dcf_velocity_from_course(NAN, 0.0f, &east, &north), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_velocity_from_course(13.0f, 0.0f, NULL, &north), GVF_DCF_STATUS_NULL_POINTER);
}

static void test_status_names(void) {
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_OK), "GVF_DCF_STATUS_OK") == 0, "OK name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_EMPTY_SLOT), "GVF_DCF_STATUS_EMPTY_SLOT") == 0, "last name");
  CHECK(strcmp(gvf_dcf_status_name(-1), "GVF_DCF_STATUS_UNKNOWN") == 0, "unknown name");
  CHECK(strcmp(gvf_dcf_status_name(1000), "GVF_DCF_STATUS_UNKNOWN") == 0, "unknown name");
}

int main(void) {
  test_defaults_and_init();
  test_uninitialized_state_is_refused();
  test_neighbor_table();
  test_step();
  test_corrupted_state();
  test_plain_gvf();
  test_status_names();
  printf("api_test: %d failed checks\n", check_failures);
  return check_failures == 0 ? 0 : 1;
}
