/*
 * A caller built against an older header (tests/c/old_header/gvf_dcf_v1.h: the last header whose
 * state was a transparent struct; its versioned structs are the first published layouts), run
 * against today's library. Every struct the library reads or writes lives in a heap block of
 * exactly the size the old header gives it, so that a read or write past the caller's struct is
 * an invalid access under ASan and valgrind. Then structs 4 bytes shorter than the first published
 * size: refused with GVF_DCF_STATUS_STRUCT_SIZE after reading the size alone.
 * Built by tests/c_api.rs and by scripts/c-sanitizers.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "old_header/gvf_dcf_v1.h"
/* check.h includes "gvf_dcf.h": its include guard is the old header's, so the old one stays. */
#include "check.h"

int check_failures = 0;

/* A heap block of exactly `size` bytes holding `value`'s first `size` bytes. */
static void *exact_copy(const void *value, size_t size) {
  void *block = malloc(size);
  if (block == NULL) {
    printf("out of memory\n");
    exit(2);
  }
  memcpy(block, value, size);
  return block;
}

#define EXACT(type) ((type *)exact_copy(&(type){0}, sizeof(type)))

/* Three aircraft in formation, the old caller's way: every struct its header's size. */
static void test_formation_from_an_old_caller(void) {
  gvf_dcf_config *config = EXACT(gvf_dcf_config);
  CHECK_STATUS(gvf_dcf_config_default(config), GVF_DCF_STATUS_OK);
  CHECK(config->struct_size == sizeof(gvf_dcf_config), "config_default writes the old caller's size");
  gvf_dcf_state *states[3];
  for (int i = 0; i < 3; i++) {
    states[i] = EXACT(gvf_dcf_state);
    CHECK_STATUS(gvf_dcf_init(states[i], (uint8_t)(i + 1), config), GVF_DCF_STATUS_OK);
    for (int j = 0; j < 3; j++) {
      if (j != i) {
        CHECK_STATUS(gvf_dcf_register_neighbor(states[i], (uint8_t)(j + 1), (float)(j - i) * 2.0944f),
                     GVF_DCF_STATUS_OK);
      }
    }
  }
  gvf_dcf_tick_input *input = EXACT(gvf_dcf_tick_input);
  gvf_dcf_tick_output *output = EXACT(gvf_dcf_tick_output);
  CHECK_STATUS(gvf_dcf_tick_input_init(input), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_tick_output_init(output), GVF_DCF_STATUS_OK);
  float theta[3] = {0.0f, 0.5f, 1.0f};
  for (uint32_t tick = 0; tick < 20; tick++) {
    for (int i = 0; i < 3; i++) {
      float c = cosf(theta[i]), s = sinf(theta[i]);
      input->vehicle.position_east_m = 80.0f * c;
      input->vehicle.position_north_m = 80.0f * s;
      input->vehicle.velocity_east_mps = 13.0f * s;
      input->vehicle.velocity_north_mps = -13.0f * c;
      input->now_ms = 1000 + 50 * tick;
      CHECK_STATUS(gvf_dcf_step(states[i], input, output), GVF_DCF_STATUS_OK);
      CHECK(output->struct_size == sizeof(gvf_dcf_tick_output), "the caller's size stays");
      CHECK(isfinite(output->gvf.roll_setpoint_rad) && fabsf(output->gvf.roll_setpoint_rad) <= 0.7f,
            "a bounded roll");
      for (int j = 0; j < 3; j++) {
        if (j != i) {
          CHECK_STATUS(gvf_dcf_receive_phase(states[j], (uint8_t)(i + 1), output->theta_rad, input->now_ms),
                       GVF_DCF_STATUS_OK);
        }
      }
    }
  }
  CHECK(output->fresh_count == 2 && output->neighbor_count == 2, "both neighbours fresh");

  gvf_dcf_config *read_back = EXACT(gvf_dcf_config);
  read_back->struct_size = sizeof(gvf_dcf_config);
  CHECK_STATUS(gvf_dcf_get_config(states[0], read_back), GVF_DCF_STATUS_OK);
  CHECK(memcmp(read_back, config, sizeof(gvf_dcf_config)) == 0, "the configuration reads back");
  CHECK_STATUS(gvf_dcf_set_config(states[0], read_back), GVF_DCF_STATUS_OK);

  gvf_dcf_neighbor_info *info = EXACT(gvf_dcf_neighbor_info);
  CHECK_STATUS(gvf_dcf_neighbor_info_init(info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(states[0], 0, 2000, info), GVF_DCF_STATUS_OK);
  CHECK(info->id == 2 && info->has_phase == 1, "the neighbour in slot 0");

  /* The ellipse and the wind, as the old header declares them. */
  CHECK_STATUS(gvf_dcf_set_ellipse(states[1], 160.0f, 80.0f, 0.3f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step_ellipse(states[1], input, output), GVF_DCF_STATUS_OK);
  gvf_dcf_wind *wind = EXACT(gvf_dcf_wind);
  CHECK_STATUS(gvf_dcf_wind_init(wind), GVF_DCF_STATUS_OK);
  wind->east_mps = 5.0f;
  wind->airspeed_mps = 13.0f;
  CHECK_STATUS(gvf_dcf_set_wind_bound(states[2], 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_wind(states[2], wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step_wind(states[2], input, output), GVF_DCF_STATUS_OK);
  uint32_t active = 0;
  gvf_dcf_wind *got = EXACT(gvf_dcf_wind);
  got->struct_size = sizeof(gvf_dcf_wind);
  CHECK_STATUS(gvf_dcf_get_wind(states[2], got, &active), GVF_DCF_STATUS_OK);
  CHECK(active == 1 && got->east_mps == 5.0f, "the wind reads back");

  /* The plain orbits. */
  gvf_dcf_gvf_params *params = EXACT(gvf_dcf_gvf_params);
  gvf_dcf_ellipse *ellipse = EXACT(gvf_dcf_ellipse);
  gvf_dcf_gvf_output *gvf = EXACT(gvf_dcf_gvf_output);
  CHECK_STATUS(gvf_dcf_gvf_params_default(params), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_ellipse_init(ellipse), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_output_init(gvf), GVF_DCF_STATUS_OK);
  ellipse->a_m = 120.0f;
  ellipse->b_m = 60.0f;
  CHECK_STATUS(gvf_dcf_gvf_circle(params, 0.0f, 0.0f, 60.0f, &input->vehicle, gvf), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(params, ellipse, &input->vehicle, gvf), GVF_DCF_STATUS_OK);
  CHECK(isfinite(gvf->roll_setpoint_rad), "a finite plain orbit");
  float radius = 0.0f;
  CHECK_STATUS(gvf_dcf_confinement_radius(config, 2, &radius), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(radius, 80.0 + 2.0 * 10.0 * 3.14159265, 1e-3, 0.0);

  for (int i = 0; i < 3; i++) {
    free(states[i]);
  }
  free(config);
  free(read_back);
  free(input);
  free(output);
  free(info);
  free(wind);
  free(got);
  free(params);
  free(ellipse);
  free(gvf);
}

/* A heap block 4 bytes shorter than the struct the old header declares, its struct_size saying so:
 * the library reads the size alone and refuses it. */
static void *short_block(const void *value, size_t size) {
  void *block = exact_copy(value, size - 4);
  uint32_t short_size = (uint32_t)(size - 4);
  memcpy(block, &short_size, sizeof short_size);
  return block;
}

#define SHORT(value) short_block(&(value), sizeof(value))

static void test_structs_four_bytes_short(void) {
  gvf_dcf_config config;
  CHECK_STATUS(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
  gvf_dcf_state *state = EXACT(gvf_dcf_state);
  CHECK_STATUS(gvf_dcf_init(state, 1, &config), GVF_DCF_STATUS_OK);
  gvf_dcf_config *short_config = SHORT(config);
  CHECK_STATUS(gvf_dcf_init(state, 1, short_config), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_set_config(state, short_config), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_get_config(state, short_config), GVF_DCF_STATUS_STRUCT_SIZE);
  float radius = 0.0f;
  CHECK_STATUS(gvf_dcf_confinement_radius(short_config, 1, &radius), GVF_DCF_STATUS_STRUCT_SIZE);

  gvf_dcf_tick_input input;
  gvf_dcf_tick_output output;
  CHECK_STATUS(gvf_dcf_tick_input_init(&input), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);
  input.vehicle.position_east_m = 80.0f;
  input.vehicle.velocity_north_mps = -13.0f;
  gvf_dcf_tick_input *short_input = SHORT(input);
  gvf_dcf_tick_output *short_output = SHORT(output);
  CHECK_STATUS(gvf_dcf_step(state, short_input, &output), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_step(state, &input, short_output), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_step_wind(state, short_input, &output), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_step_ellipse(state, &input, short_output), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_step(state, &input, &output), GVF_DCF_STATUS_OK);

  gvf_dcf_wind wind;
  CHECK_STATUS(gvf_dcf_wind_init(&wind), GVF_DCF_STATUS_OK);
  gvf_dcf_wind *short_wind = SHORT(wind);
  CHECK_STATUS(gvf_dcf_set_wind(state, short_wind), GVF_DCF_STATUS_STRUCT_SIZE);
  uint32_t active = 0;
  CHECK_STATUS(gvf_dcf_get_wind(state, short_wind, &active), GVF_DCF_STATUS_STRUCT_SIZE);

  gvf_dcf_neighbor_info info;
  CHECK_STATUS(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(state, 2, 0.5f), GVF_DCF_STATUS_OK);
  gvf_dcf_neighbor_info *short_info = SHORT(info);
  CHECK_STATUS(gvf_dcf_get_neighbor(state, 0, 1000, short_info), GVF_DCF_STATUS_STRUCT_SIZE);

  gvf_dcf_gvf_params params;
  gvf_dcf_ellipse ellipse;
  gvf_dcf_gvf_output gvf;
  CHECK_STATUS(gvf_dcf_gvf_params_default(&params), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_ellipse_init(&ellipse), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_gvf_output_init(&gvf), GVF_DCF_STATUS_OK);
  ellipse.a_m = 120.0f;
  ellipse.b_m = 60.0f;
  gvf_dcf_gvf_params *short_params = SHORT(params);
  gvf_dcf_ellipse *short_ellipse = SHORT(ellipse);
  gvf_dcf_gvf_output *short_gvf = SHORT(gvf);
  CHECK_STATUS(gvf_dcf_gvf_circle(short_params, 0.0f, 0.0f, 60.0f, &input.vehicle, &gvf), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_gvf_circle(&params, 0.0f, 0.0f, 60.0f, &input.vehicle, short_gvf), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, short_ellipse, &input.vehicle, &gvf), GVF_DCF_STATUS_STRUCT_SIZE);
  CHECK_STATUS(gvf_dcf_gvf_ellipse(&params, &ellipse, &input.vehicle, short_gvf), GVF_DCF_STATUS_STRUCT_SIZE);

  free(state);
  free(short_config);
  free(short_input);
  free(short_output);
  free(short_wind);
  free(short_info);
  free(short_params);
  free(short_ellipse);
  free(short_gvf);
}

int main(void) {
  test_formation_from_an_old_caller();
  test_structs_four_bytes_short();
  printf("old_caller: %d failed checks\n", check_failures);
  return check_failures == 0 ? 0 : 1;
}
