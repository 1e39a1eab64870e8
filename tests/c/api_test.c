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
_Static_assert(sizeof(gvf_dcf_config) == 40, "config layout");
_Static_assert(sizeof(gvf_dcf_state) == 8 * GVF_DCF_STATE_WORDS, "the state is opaque storage");
struct state_alignment { char c; gvf_dcf_state state; };
_Static_assert(offsetof(struct state_alignment, state) == 8, "the state's storage is 8-byte aligned");
_Static_assert(sizeof(gvf_dcf_wind) == 16, "wind layout");
_Static_assert(sizeof(gvf_dcf_vehicle) == 20, "vehicle layout");
_Static_assert(sizeof(gvf_dcf_tick_input) == 36, "tick input layout");
_Static_assert(sizeof(gvf_dcf_gvf_output) == 32, "gvf output layout");
_Static_assert(sizeof(gvf_dcf_tick_output) == 52 + 4 * GVF_DCF_MAX_NEIGHBORS, "tick output layout");
_Static_assert(sizeof(gvf_dcf_neighbor_info) == 20, "neighbour info layout");
_Static_assert(sizeof(gvf_dcf_gvf_params) == 20, "gvf params layout");
_Static_assert(sizeof(gvf_dcf_ellipse) == 24, "ellipse layout");
_Static_assert(GVF_DCF_MAX_NEIGHBORS >= 8, "at least 8 neighbours");

/* Every struct the caller allocates and passes by pointer starts with its struct_size. */
_Static_assert(offsetof(gvf_dcf_config, struct_size) == 0 && offsetof(gvf_dcf_gvf_params, struct_size) == 0 &&
                   offsetof(gvf_dcf_ellipse, struct_size) == 0 && offsetof(gvf_dcf_gvf_output, struct_size) == 0 &&
                   offsetof(gvf_dcf_tick_input, struct_size) == 0 && offsetof(gvf_dcf_tick_output, struct_size) == 0 &&
                   offsetof(gvf_dcf_neighbor_info, struct_size) == 0 && offsetof(gvf_dcf_wind, struct_size) == 0,
               "struct_size first");

/* Status values are fixed forever. */
_Static_assert(GVF_DCF_STATUS_OK == 0 && GVF_DCF_STATUS_NULL_POINTER == 1 && GVF_DCF_STATUS_NOT_FINITE == 2 &&
                   GVF_DCF_STATUS_OUT_OF_RANGE == 3 && GVF_DCF_STATUS_INVALID_CONFIG == 4 &&
                   GVF_DCF_STATUS_NOT_INITIALIZED == 5 && GVF_DCF_STATUS_INVALID_ID == 6 &&
                   GVF_DCF_STATUS_TABLE_FULL == 7 && GVF_DCF_STATUS_CONFINEMENT == 8 &&
                   GVF_DCF_STATUS_UNKNOWN_NEIGHBOR == 9 && GVF_DCF_STATUS_NOT_ADDRESSED == 10 &&
                   GVF_DCF_STATUS_DEGENERATE == 11 && GVF_DCF_STATUS_EMPTY_SLOT == 12 &&
                   GVF_DCF_STATUS_STRUCT_SIZE == 13 && GVF_DCF_STATUS_SHAPE_MISMATCH == 14 &&
                   GVF_DCF_STATUS_NOT_READY == 15 && GVF_DCF_STATUS_PHASE_GATED == 16,
               "status values");
_Static_assert(GVF_DCF_SHAPE_CIRCLE == 0 && GVF_DCF_SHAPE_ELLIPSE == 1, "shape values");

static gvf_dcf_config default_config(void) {
  gvf_dcf_config config;
  CHECK_STATUS(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
  return config;
}

static gvf_dcf_tick_input input_at(float east_m, float north_m, float v_east, float v_north) {
  gvf_dcf_tick_input input;
  CHECK_STATUS(gvf_dcf_tick_input_init(&input), GVF_DCF_STATUS_OK);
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

/* A versioned struct filled with the poison pattern behind a struct_size of `size`: with the right
 * size, the size check passes and any other refusal must still write nothing. */
static void poison_sized(void *p, size_t n, uint32_t size) {
  poison(p, n);
  memcpy(p, &size, sizeof size);
}
#define POISON_SIZED(obj) poison_sized(&(obj), sizeof(obj), (uint32_t)sizeof(obj))

/* The struct_size is the right one and every other byte still holds the poison. */
static int is_poisoned_sized(const void *p, size_t n) {
  uint32_t size;
  memcpy(&size, p, sizeof size);
  return size == (uint32_t)n && is_poisoned((const unsigned char *)p + sizeof size, n - sizeof size);
}

/* The struct_size values a struct of `size` bytes is refused with: never initialised (0), a smaller
 * and a larger version of the struct, and the poison pattern. */
#define N_WRONG_SIZES 4
static uint32_t wrong_size(size_t size, int i) {
  switch (i) {
    case 0:
      return 0u;
    case 1:
      return (uint32_t)size - 4u;
    case 2:
      return (uint32_t)size + 4u;
    default:
      return 0xA5A5A5A5u;
  }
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
  POISON_SIZED(read_back);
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
  POISON_SIZED(output);
  gvf_dcf_config config = default_config();
  gvf_dcf_config config_out;
  POISON_SIZED(config_out);
  uint8_t count = 0;
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK(is_poisoned_sized(&output, sizeof output), "a refused step writes nothing");
  CHECK_STATUS(gvf_dcf_get_config(&state, &config_out), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK(is_poisoned_sized(&config_out, sizeof config_out), "a refused get_config writes nothing");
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
  CHECK_STATUS(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 350, &info), GVF_DCF_STATUS_OK);
  CHECK(info.id == 2 && info.has_phase == 1 && info.age_ms == 250, "slot 0: id %u has %u age %u", info.id,
        info.has_phase, (unsigned)info.age_ms);
  CHECK_CLOSE(info.sigma_rad, 1.0, 1e-6, 0.0);
  CHECK_CLOSE(info.theta_rad, 0.25, 1e-6, 0.0);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 1, 350, &info), GVF_DCF_STATUS_OK);
  CHECK(info.id == 3 && info.has_phase == 0 && info.age_ms == UINT32_MAX, "slot 1 never heard");
  POISON_SIZED(info);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 3, 350, &info), GVF_DCF_STATUS_EMPTY_SLOT);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, GVF_DCF_MAX_NEIGHBORS, 350, &info), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 350, NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK(is_poisoned_sized(&info, sizeof info), "refused reads write nothing");

  /* Configuration changes that the table cannot take. */
  gvf_dcf_config smaller = config;
  smaller.max_neighbors = 2;
  CHECK_STATUS(gvf_dcf_set_config(&state, &smaller), GVF_DCF_STATUS_TABLE_FULL);
  gvf_dcf_config aggressive = config;
  aggressive.gain_k = 10.0f; /* 80 - 3 pi 10 < 0 */
  CHECK_STATUS(gvf_dcf_set_config(&state, &aggressive), GVF_DCF_STATUS_CONFINEMENT);
  gvf_dcf_config read_back;
  CHECK_STATUS(gvf_dcf_config_default(&read_back), GVF_DCF_STATUS_OK);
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
  CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);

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
  CHECK_STATUS(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, input.now_ms, &info), GVF_DCF_STATUS_OK);
  CHECK(info.age_ms == 1501, "stale, age %u", (unsigned)info.age_ms);
  CHECK_CLOSE(output.radius_command_m, 80.0, 0.0, 0.0);

  /* Bad inputs: nothing written. */
  gvf_dcf_tick_output untouched;
  POISON_SIZED(untouched);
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
  CHECK(is_poisoned_sized(&untouched, sizeof untouched), "refused steps write nothing");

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

/* The word of a state's storage that holds the shape's tag: the one that goes from 0 (circles) to
 * 1 (ellipses) when the state turns to ellipses (no float of the ellipse's table has the bits of 1).
 * The layout is the library's; the test finds the tag rather than knowing where it is. */
static size_t shape_tag_word(const gvf_dcf_state *circles, const gvf_dcf_state *ellipses) {
  const uint32_t *a = (const uint32_t *)(const void *)circles;
  const uint32_t *b = (const uint32_t *)(const void *)ellipses;
  size_t found = SIZE_MAX, count = 0;
  for (size_t i = 0; i < sizeof(gvf_dcf_state) / 4; i++) {
    if (a[i] == 0 && b[i] == 1) {
      found = i;
      count++;
    }
  }
  CHECK(count == 1, "one word holds the shape's tag (found %lu)", (unsigned long)count);
  return found;
}

/* A state overwritten by hand (against the rules) still gets clear statuses: a shape tag no setter
 * writes is refused by every call that flies a shape (never flown as a circle), a blank state is not
 * initialised, and nothing is written. (Overwritten configurations and tables: the Rust tests of src/ffi/tick.rs.) */
static void test_corrupted_state(void) {
  gvf_dcf_config config = default_config();
  gvf_dcf_state state, ellipses;
  memset(&state, 0, sizeof state); /* read word by word below, past the library's state too */
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.1f, 1000), GVF_DCF_STATUS_OK);
  ellipses = state;
  CHECK_STATUS(gvf_dcf_set_ellipse(&ellipses, 160.0f, 80.0f, 0.3f), GVF_DCF_STATUS_OK);
  size_t tag = shape_tag_word(&state, &ellipses);
  gvf_dcf_tick_input input = input_at(80.0f, 0.0f, 0.0f, -13.0f);
  gvf_dcf_tick_output output;
  POISON_SIZED(output);
  if (tag != SIZE_MAX) {
    const uint32_t unknown[] = {2u, 3u, 0x80000000u, 0xFFFFFFFFu};
    for (size_t i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
      gvf_dcf_state bad = state;
      uint32_t *words = (uint32_t *)(void *)&bad;
      words[tag] = unknown[i];
      CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_SHAPE_MISMATCH);
      CHECK_STATUS(gvf_dcf_step_ellipse(&bad, &input, &output), GVF_DCF_STATUS_SHAPE_MISMATCH);
      CHECK_STATUS(gvf_dcf_step_wind(&bad, &input, &output), GVF_DCF_STATUS_SHAPE_MISMATCH);
      CHECK_STATUS(gvf_dcf_register_neighbor(&bad, 3, 0.5f), GVF_DCF_STATUS_SHAPE_MISMATCH);
      CHECK_STATUS(gvf_dcf_set_config(&bad, &config), GVF_DCF_STATUS_SHAPE_MISMATCH);
      float disc = 0.0f;
      CHECK_STATUS(gvf_dcf_get_confinement_radius(&bad, 1, &disc), GVF_DCF_STATUS_SHAPE_MISMATCH);
      uint32_t shape = 7;
      CHECK_STATUS(gvf_dcf_get_shape(&bad, &shape), GVF_DCF_STATUS_OK);
      CHECK(shape == unknown[i], "get_shape reports the stored value as it is");
    }
    /* The tag itself is what decides: put back, the state flies again. */
    gvf_dcf_state back = state;
    ((uint32_t *)(void *)&back)[tag] = GVF_DCF_SHAPE_CIRCLE;
    CHECK_STATUS(gvf_dcf_step_ellipse(&back, &input, &output), GVF_DCF_STATUS_SHAPE_MISMATCH);
  }
  CHECK(is_poisoned_sized(&output, sizeof output), "refused steps on a corrupted state write nothing");
  gvf_dcf_state bad;
  memset(&bad, 0, sizeof bad);
  CHECK_STATUS(gvf_dcf_step(&bad, &input, &output), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK(is_poisoned_sized(&output, sizeof output), "a blank state's step writes nothing");
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
}

static void test_plain_gvf(void) {
  gvf_dcf_gvf_params params;
  CHECK_STATUS(gvf_dcf_gvf_params_default(&params), GVF_DCF_STATUS_OK);
  params.direction = -1;
  gvf_dcf_vehicle vehicle = {60.0f, 0.0f, 0.0f, 13.0f, 0.0f};
  gvf_dcf_gvf_output output;
  CHECK_STATUS(gvf_dcf_gvf_output_init(&output), GVF_DCF_STATUS_OK);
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
  gvf_dcf_ellipse ellipse;
  CHECK_STATUS(gvf_dcf_ellipse_init(&ellipse), GVF_DCF_STATUS_OK);
  ellipse.a_m = 120.0f;
  ellipse.b_m = 60.0f;
  ellipse.alpha_rad = 1.57079633f;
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

/* Every versioned struct made the documented ways is accepted: by its init (or _default) function,
 * and by the C99 designated initialiser { .struct_size = sizeof(struct ...) } with fields by name. */
static void test_struct_size_accepted(void) {
  /* gvf_dcf_config: input of init, set_config and confinement_radius, output of get_config */
  gvf_dcf_config config;
  poison(&config, sizeof config);
  CHECK_STATUS(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
  CHECK(config.struct_size == sizeof(struct gvf_dcf_config), "config_default writes the size, got %lu",
        (unsigned long)config.struct_size);
  struct gvf_dcf_config designated = {.struct_size = sizeof(struct gvf_dcf_config),
                                      .radius_m = 80.0f,
                                      .gain_k = 10.0f,
                                      .gain_ke = 1.0f,
                                      .gain_kn = 1.0f,
                                      .direction = 1,
                                      .roll_max_rad = 0.7f,
                                      .timeout_ms = 1500,
                                      .max_neighbors = 4,
                                      .predict_phase = 1};
  CHECK(memcmp(&designated, &config, sizeof config) == 0, "the designated defaults are config_default's");
  gvf_dcf_state state;
  float disc_m = 0.0f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &designated), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_config(&state, &designated), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_confinement_radius(&designated, 1, &disc_m), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_config(&state, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_confinement_radius(&config, 1, &disc_m), GVF_DCF_STATUS_OK);
  gvf_dcf_config out_by_function;
  CHECK_STATUS(gvf_dcf_config_default(&out_by_function), GVF_DCF_STATUS_OK);
  out_by_function.radius_m = 123.0f; /* overwritten by get_config */
  CHECK_STATUS(gvf_dcf_get_config(&state, &out_by_function), GVF_DCF_STATUS_OK);
  struct gvf_dcf_config out_designated = {.struct_size = sizeof(struct gvf_dcf_config)};
  CHECK_STATUS(gvf_dcf_get_config(&state, &out_designated), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&out_by_function, &config, sizeof config) == 0 && memcmp(&out_designated, &config, sizeof config) == 0,
        "get_config into either initialised config");

  /* gvf_dcf_neighbor_info: output of get_neighbor */
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.25f, 900), GVF_DCF_STATUS_OK);
  gvf_dcf_neighbor_info info;
  poison(&info, sizeof info);
  CHECK_STATUS(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK);
  struct gvf_dcf_neighbor_info info_designated = {.struct_size = sizeof(struct gvf_dcf_neighbor_info)};
  CHECK(memcmp(&info, &info_designated, sizeof info) == 0, "neighbor_info_init: the size, every other byte 0");
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 1000, &info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 1000, &info_designated), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&info, &info_designated, sizeof info) == 0 && info.struct_size == sizeof info && info.id == 2 &&
            info.age_ms == 100,
        "get_neighbor into either initialised info");

  /* gvf_dcf_tick_input and gvf_dcf_tick_output: gvf_dcf_step */
  gvf_dcf_tick_input input;
  poison(&input, sizeof input);
  CHECK_STATUS(gvf_dcf_tick_input_init(&input), GVF_DCF_STATUS_OK);
  struct gvf_dcf_tick_input input_designated = {.struct_size = sizeof(struct gvf_dcf_tick_input)};
  CHECK(memcmp(&input, &input_designated, sizeof input) == 0, "tick_input_init: the size, every other byte 0");
  input.vehicle.position_east_m = 80.0f;
  input.vehicle.velocity_north_mps = -13.0f;
  input.now_ms = 1000;
  input_designated.vehicle.position_east_m = 80.0f;
  input_designated.vehicle.velocity_north_mps = -13.0f;
  input_designated.now_ms = 1000;
  gvf_dcf_tick_output output;
  poison(&output, sizeof output);
  CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);
  CHECK(output.struct_size == sizeof output && output.radius_command_m == 0.0f && output.gvf.roll_setpoint_rad == 0.0f &&
            output.neighbor_count == 0 && output.reserved == 0,
        "tick_output_init: the size, values 0");
  struct gvf_dcf_tick_output output_designated = {.struct_size = sizeof(struct gvf_dcf_tick_output)};
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step(&state, &input_designated, &output_designated), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&output, &output_designated, sizeof output) == 0, "the same tick into either initialised output");
  CHECK(output.struct_size == sizeof output && output.gvf.struct_size == sizeof output.gvf,
        "a tick output holds valid sizes, its own and its gvf output's (the glue copies both)");

  /* gvf_dcf_gvf_params, gvf_dcf_ellipse and gvf_dcf_gvf_output: the plain orbits */
  gvf_dcf_gvf_params params;
  poison(&params, sizeof params);
  CHECK_STATUS(gvf_dcf_gvf_params_default(&params), GVF_DCF_STATUS_OK);
  struct gvf_dcf_gvf_params params_designated = {
      .struct_size = sizeof(struct gvf_dcf_gvf_params), .gain_ke = 1.0f, .gain_kn = 1.0f, .direction = 1, .roll_max_rad = 0.7f};
  CHECK(memcmp(&params, &params_designated, sizeof params) == 0, "gvf_params_default: ke = kn = 1, s = +1, 0.7 rad");
  gvf_dcf_vehicle vehicle = {60.0f, 0.0f, 0.0f, -13.0f, 0.0f}; /* clockwise on the 60 m circle */
  gvf_dcf_gvf_output gvf_out;
  poison(&gvf_out, sizeof gvf_out);
  CHECK_STATUS(gvf_dcf_gvf_output_init(&gvf_out), GVF_DCF_STATUS_OK);
  struct gvf_dcf_gvf_output gvf_out_designated = {.struct_size = sizeof(struct gvf_dcf_gvf_output)};
  CHECK(memcmp(&gvf_out, &gvf_out_designated, sizeof gvf_out) == 0, "gvf_output_init: the size, every other byte 0");
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 60.0f, &vehicle, &gvf_out), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_circle(&params_designated, 0.0f, 0.0f, 60.0f, &vehicle, &gvf_out_designated),
               GVF_DCF_STATUS_OK);
  CHECK(memcmp(&gvf_out, &gvf_out_designated, sizeof gvf_out) == 0 && gvf_out.struct_size == sizeof gvf_out,
        "the same circle with either initialised params and output");
  CHECK_CLOSE(gvf_out.omega_rad_s, -13.0 / 60.0, 1e-6, 1e-5);
  gvf_dcf_ellipse ellipse;
  poison(&ellipse, sizeof ellipse);
  CHECK_STATUS(gvf_dcf_ellipse_init(&ellipse), GVF_DCF_STATUS_OK);
  struct gvf_dcf_ellipse ellipse_designated = {.struct_size = sizeof(struct gvf_dcf_ellipse)};
  CHECK(memcmp(&ellipse, &ellipse_designated, sizeof ellipse) == 0, "ellipse_init: the size, every other byte 0");
  ellipse.a_m = 60.0f;
  ellipse.b_m = 60.0f;
  ellipse_designated.a_m = 60.0f;
  ellipse_designated.b_m = 60.0f;
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &gvf_out), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params_designated, &ellipse_designated, &vehicle, &gvf_out_designated),
               GVF_DCF_STATUS_OK);
  CHECK(memcmp(&gvf_out, &gvf_out_designated, sizeof gvf_out) == 0, "the same ellipse with either initialised ellipse");
}

/* A wrong struct_size (never initialised, another version's, poison) is refused with
 * GVF_DCF_STATUS_STRUCT_SIZE on every versioned input and output, and nothing is written: neither
 * the output (its wrong struct_size included) nor the state. */
static void test_struct_size_refused(void) {
  gvf_dcf_config config = default_config();
  config.gain_k = 1.0f;
  gvf_dcf_state state, state_before;
  memset(&state, 0, sizeof state); /* compared byte for byte: the storage past the library's state too */
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.25f, 900), GVF_DCF_STATUS_OK);
  memcpy(&state_before, &state, sizeof state);
  gvf_dcf_tick_input input = input_at(80.0f, 0.0f, 0.0f, -13.0f);
  gvf_dcf_gvf_params params;
  CHECK_STATUS(gvf_dcf_gvf_params_default(&params), GVF_DCF_STATUS_OK);
  gvf_dcf_ellipse ellipse;
  CHECK_STATUS(gvf_dcf_ellipse_init(&ellipse), GVF_DCF_STATUS_OK);
  ellipse.a_m = 60.0f;
  ellipse.b_m = 60.0f;
  gvf_dcf_vehicle vehicle = {60.0f, 0.0f, 0.0f, -13.0f, 0.0f};

  for (int i = 0; i < N_WRONG_SIZES; i++) {
    unsigned long w = (unsigned long)wrong_size(sizeof(gvf_dcf_config), i); /* for the messages */

    /* configurations: init (of a made state and of a fresh one), set_config, confinement_radius */
    gvf_dcf_config bad_config = config;
    bad_config.struct_size = wrong_size(sizeof bad_config, i);
    CHECK_STATUS(gvf_dcf_init(&state, 1, &bad_config), GVF_DCF_STATUS_STRUCT_SIZE);
    gvf_dcf_state fresh;
    poison(&fresh, sizeof fresh);
    CHECK_STATUS(gvf_dcf_init(&fresh, 1, &bad_config), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(is_poisoned(&fresh, sizeof fresh), "init refused for the size writes nothing (wrong size %#lx)", w);
    CHECK_STATUS(gvf_dcf_set_config(&state, &bad_config), GVF_DCF_STATUS_STRUCT_SIZE);
    float disc_m = -1.0f;
    CHECK_STATUS(gvf_dcf_confinement_radius(&bad_config, 1, &disc_m), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(disc_m == -1.0f, "confinement_radius refused for the size writes nothing (wrong size %#lx)", w);

    /* get_config's output */
    gvf_dcf_config config_out, config_out_before;
    poison_sized(&config_out, sizeof config_out, wrong_size(sizeof config_out, i));
    memcpy(&config_out_before, &config_out, sizeof config_out);
    CHECK_STATUS(gvf_dcf_get_config(&state, &config_out), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&config_out, &config_out_before, sizeof config_out) == 0,
          "get_config refused for the size writes nothing (wrong size %#lx)", w);

    /* gvf_dcf_step: the input, then the output */
    gvf_dcf_tick_output output, output_before;
    POISON_SIZED(output);
    memcpy(&output_before, &output, sizeof output);
    gvf_dcf_tick_input bad_input = input;
    bad_input.struct_size = wrong_size(sizeof bad_input, i);
    CHECK_STATUS(gvf_dcf_step(&state, &bad_input, &output), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&output, &output_before, sizeof output) == 0, "step refused for the input's size writes nothing (%#lx)",
          (unsigned long)bad_input.struct_size);
    gvf_dcf_tick_output bad_output, bad_output_before;
    poison_sized(&bad_output, sizeof bad_output, wrong_size(sizeof bad_output, i));
    memcpy(&bad_output_before, &bad_output, sizeof bad_output);
    CHECK_STATUS(gvf_dcf_step(&state, &input, &bad_output), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&bad_output, &bad_output_before, sizeof bad_output) == 0,
          "step refused for the output's size writes nothing (%#lx)", (unsigned long)bad_output.struct_size);
    CHECK_STATUS(gvf_dcf_step(&state, &bad_input, &bad_output), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&bad_output, &bad_output_before, sizeof bad_output) == 0,
          "step refused for both sizes writes nothing (%#lx)", (unsigned long)bad_output.struct_size);

    /* the plain orbits: params, ellipse, output */
    gvf_dcf_gvf_output gvf_out, gvf_out_before;
    POISON_SIZED(gvf_out);
    memcpy(&gvf_out_before, &gvf_out, sizeof gvf_out);
    gvf_dcf_gvf_params bad_params = params;
    bad_params.struct_size = wrong_size(sizeof bad_params, i);
    CHECK_STATUS(gvf_dcf_gvf_circle(&bad_params, 0.0f, 0.0f, 60.0f, &vehicle, &gvf_out), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK_STATUS(gvf_dcf_gvf_ellipse(&bad_params, &ellipse, &vehicle, &gvf_out), GVF_DCF_STATUS_STRUCT_SIZE);
    gvf_dcf_ellipse bad_ellipse = ellipse;
    bad_ellipse.struct_size = wrong_size(sizeof bad_ellipse, i);
    CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &bad_ellipse, &vehicle, &gvf_out), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&gvf_out, &gvf_out_before, sizeof gvf_out) == 0,
          "orbits refused for the params' or the ellipse's size write nothing (%#lx)", (unsigned long)bad_params.struct_size);
    gvf_dcf_gvf_output bad_gvf_out, bad_gvf_out_before;
    poison_sized(&bad_gvf_out, sizeof bad_gvf_out, wrong_size(sizeof bad_gvf_out, i));
    memcpy(&bad_gvf_out_before, &bad_gvf_out, sizeof bad_gvf_out);
    CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 60.0f, &vehicle, &bad_gvf_out), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &bad_gvf_out), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&bad_gvf_out, &bad_gvf_out_before, sizeof bad_gvf_out) == 0,
          "orbits refused for the output's size write nothing (%#lx)", (unsigned long)bad_gvf_out.struct_size);

    /* get_neighbor's output */
    gvf_dcf_neighbor_info info, info_before;
    poison_sized(&info, sizeof info, wrong_size(sizeof info, i));
    memcpy(&info_before, &info, sizeof info);
    CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 1000, &info), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK(memcmp(&info, &info_before, sizeof info) == 0, "get_neighbor refused for the size writes nothing (%#lx)",
          (unsigned long)info.struct_size);

    CHECK(memcmp(&state, &state_before, sizeof state) == 0, "refusals for the size leave the state as it was (%#lx)", w);
  }

  /* the same calls with the right sizes go through: the refusals were the sizes' */
  gvf_dcf_tick_output output;
  CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK(output.fresh_count == 1, "the neighbour survived the refusals");
  gvf_dcf_gvf_output gvf_out;
  CHECK_STATUS(gvf_dcf_gvf_output_init(&gvf_out), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &vehicle, &gvf_out), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_config(&state, &config), GVF_DCF_STATUS_OK);
}

/* The init functions refuse NULL. */
static void test_init_functions_refuse_null(void) {
  CHECK_STATUS(gvf_dcf_config_default(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_gvf_params_default(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_ellipse_init(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_tick_input_init(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_tick_output_init(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_gvf_output_init(NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_neighbor_info_init(NULL), GVF_DCF_STATUS_NULL_POINTER);
}

#include "api_test_shapes_wind.inc"

static void test_status_names(void) {
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_OK), "GVF_DCF_STATUS_OK") == 0, "OK name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_EMPTY_SLOT), "GVF_DCF_STATUS_EMPTY_SLOT") == 0, "empty slot name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_STRUCT_SIZE), "GVF_DCF_STATUS_STRUCT_SIZE") == 0, "struct size name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_SHAPE_MISMATCH), "GVF_DCF_STATUS_SHAPE_MISMATCH") == 0, "shape name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_NOT_READY), "GVF_DCF_STATUS_NOT_READY") == 0, "not ready name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_PHASE_GATED), "GVF_DCF_STATUS_PHASE_GATED") == 0, "last name");
  CHECK(strcmp(gvf_dcf_status_name(GVF_DCF_STATUS_PHASE_GATED + 1), "GVF_DCF_STATUS_UNKNOWN") == 0, "past the last");
  CHECK(strcmp(gvf_dcf_status_name(-1), "GVF_DCF_STATUS_UNKNOWN") == 0, "unknown name");
  CHECK(strcmp(gvf_dcf_status_name(1000), "GVF_DCF_STATUS_UNKNOWN") == 0, "unknown name");
}

int main(void) {
  test_defaults_and_init();
  test_uninitialized_state_is_refused();
  test_neighbor_table();
  test_step();
  test_ellipse_formation();
  test_corrupted_state();
  test_plain_gvf();
  test_struct_size_accepted();
  test_struct_size_refused();
  test_init_functions_refuse_null();
  test_wind();
  test_wind_estimator();
  test_link();
  test_status_names();
  printf("api_test: %d failed checks\n", check_failures);
  return check_failures == 0 ? 0 : 1;
}
