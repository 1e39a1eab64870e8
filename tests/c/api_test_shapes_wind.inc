/*
 * The ellipse formation, wind and link tests of tests/c/api_test.c, which includes this file after
 * its helpers (one program, so that every build of api_test.c, host and firmware, runs them).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */

/* The ellipse formation: the state's shape, its refusals, the tick, the phase and the bound. */
static void test_ellipse_formation(void) {
  gvf_dcf_config config = default_config(); /* r = 80, k = 10, 4 neighbours */
  config.max_neighbors = GVF_DCF_MAX_NEIGHBORS;
  gvf_dcf_state state;
  uint32_t shape = 99;
  float radius = 0.0f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_shape(&state, &shape), GVF_DCF_STATUS_OK);
  CHECK(shape == GVF_DCF_SHAPE_CIRCLE, "init flies circles, shape %u", (unsigned)shape);

  /* Refusals change nothing. */
  CHECK_STATUS(gvf_dcf_set_ellipse(NULL, 160.0f, 80.0f, 0.0f), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, NAN, 80.0f, 0.0f), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 160.0f, 80.0f, INFINITY), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 0.5f, 80.0f, 0.0f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 160.0f, 20000.0f, 0.0f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 1000.0f, 10.0f, 0.0f), GVF_DCF_STATUS_INVALID_CONFIG); /* b/a 0.01 */
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  /* one neighbour, k = 10: min(1, b/a)(a - pi k) = 0.1 (40 - 31.4) < 1 m */
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 40.0f, 4.0f, 0.0f), GVF_DCF_STATUS_CONFINEMENT);
  CHECK_STATUS(gvf_dcf_get_shape(&state, &shape), GVF_DCF_STATUS_OK);
  CHECK(shape == GVF_DCF_SHAPE_CIRCLE, "a refused ellipse leaves the circle, shape %u", (unsigned)shape);
  gvf_dcf_config now = default_config();
  CHECK_STATUS(gvf_dcf_get_config(&state, &now), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(now.radius_m, 80.0, 0.0, 0.0);

  /* 160 m x 80 m, not rotated: the phase is the polar angle on the axes. */
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 160.0f, 80.0f, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_shape(&state, &shape), GVF_DCF_STATUS_OK);
  CHECK(shape == GVF_DCF_SHAPE_ELLIPSE, "shape %u", (unsigned)shape);
  CHECK_STATUS(gvf_dcf_get_config(&state, &now), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(now.radius_m, 160.0, 0.0, 0.0);
  uint8_t count = 0;
  CHECK_STATUS(gvf_dcf_neighbor_count(&state, &count), GVF_DCF_STATUS_OK);
  CHECK(count == 1, "the neighbours stay, %u", (unsigned)count);

  gvf_dcf_tick_output output, untouched;
  CHECK_STATUS(gvf_dcf_tick_output_init(&output), GVF_DCF_STATUS_OK);
  POISON_SIZED(untouched);
  gvf_dcf_tick_input input = input_at(160.0f, 0.0f, 0.0f, -13.0f); /* east end, clockwise */
  CHECK_STATUS(gvf_dcf_step(&state, &input, &untouched), GVF_DCF_STATUS_SHAPE_MISMATCH);
  CHECK(is_poisoned_sized(&untouched, sizeof untouched), "the circle tick writes nothing on an ellipse");
  CHECK_STATUS(gvf_dcf_step_ellipse(&state, &input, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.theta_rad, 0.0, 1e-5, 0.0);
  CHECK_CLOSE(output.radius_command_m, 160.0, 0.0, 0.0);
  CHECK_CLOSE(output.gvf.error, 0.0, 1e-6, 0.0);
  /* curvature at the end of the major axis a / b^2: turn rate v a / b^2, clockwise */
  CHECK_CLOSE(output.gvf.omega_rad_s, -13.0 * 160.0 / (80.0 * 80.0), 1e-5, 1e-4);
  gvf_dcf_tick_input north = input_at(0.0f, 80.0f, 13.0f, 0.0f);
  CHECK_STATUS(gvf_dcf_step_ellipse(&state, &north, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.theta_rad, 1.5707963, 1e-4, 0.0);

  /* Phase prediction on the ellipse: the neighbour's phase moves at -s v / L, L = a P(b/a) / (2 pi),
   * P(0.5) = 4.84422411 the unit ellipse's perimeter. Received 1 s before the tick. */
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.3f, 1000), GVF_DCF_STATUS_OK);
  input.now_ms = 2000;
  CHECK_STATUS(gvf_dcf_step_ellipse(&state, &input, &output), GVF_DCF_STATUS_OK);
  double rate = 13.0 / (160.0 * 4.84422411 / (2.0 * 3.14159265358979));
  CHECK_CLOSE(output.neighbor_error_rad[0], -(0.3 - rate), 1e-4, 0.0);
  CHECK_CLOSE(output.radius_command_m, 160.0 + 10.0 * (0.3 - rate), 1e-3, 0.0);

  /* Confinement: min(1, 0.5)(160 - 10 pi N) >= 1 m holds up to N = 5. */
  for (uint8_t id = 3; id <= 6; id++) {
    CHECK_STATUS(gvf_dcf_register_neighbor(&state, id, 0.0f), GVF_DCF_STATUS_OK);
  }
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 7, 0.0f), GVF_DCF_STATUS_CONFINEMENT);
  CHECK_STATUS(gvf_dcf_handle_reg_table(&state, 1, 7, 900), GVF_DCF_STATUS_CONFINEMENT);
  CHECK_STATUS(gvf_dcf_get_confinement_radius(&state, 2, &radius), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(radius, 160.0 + 20.0 * 3.14159265358979, 1e-4, 0.0);
  CHECK_STATUS(gvf_dcf_get_confinement_radius(&state, GVF_DCF_MAX_NEIGHBORS + 1, &radius), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_get_confinement_radius(&state, 1, NULL), GVF_DCF_STATUS_NULL_POINTER);
  /* b > a: the disc is the larger semi-axis, max(1, b/a)(a + pi k N). */
  CHECK_STATUS(gvf_dcf_clear_neighbors(&state), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 80.0f, 160.0f, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_confinement_radius(&state, 1, &radius), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(radius, 2.0 * (80.0 + 10.0 * 3.14159265358979), 1e-4, 0.0);
  /* set_config keeps the shape and checks its bound: a = 1.5 m would make b/a a = 3 m, fine; a
   * member of a = 0.9 m is out of range. */
  now.radius_m = 0.9f;
  CHECK_STATUS(gvf_dcf_set_config(&state, &now), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 160.0f, 80.0f, 0.0f), GVF_DCF_STATUS_OK);
  now.radius_m = 1.5f; /* b = 0.75 m: not flyable */
  CHECK_STATUS(gvf_dcf_set_config(&state, &now), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_get_config(&state, &now), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(now.radius_m, 160.0, 0.0, 0.0);

  /* Back to circles. */
  CHECK_STATUS(gvf_dcf_set_circle(&state, NAN), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_set_circle(&state, 0.5f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_circle(&state, 90.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_shape(&state, &shape), GVF_DCF_STATUS_OK);
  CHECK(shape == GVF_DCF_SHAPE_CIRCLE, "shape %u", (unsigned)shape);
  POISON_SIZED(untouched);
  CHECK_STATUS(gvf_dcf_step_ellipse(&state, &input, &untouched), GVF_DCF_STATUS_SHAPE_MISMATCH);
  CHECK(is_poisoned_sized(&untouched, sizeof untouched), "the ellipse tick writes nothing on a circle");
  gvf_dcf_tick_input on_circle = input_at(90.0f, 0.0f, 0.0f, -13.0f);
  CHECK_STATUS(gvf_dcf_step(&state, &on_circle, &output), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(output.radius_command_m, 90.0, 0.0, 0.0);

  gvf_dcf_state blank;
  poison(&blank, sizeof blank);
  CHECK_STATUS(gvf_dcf_set_ellipse(&blank, 160.0f, 80.0f, 0.0f), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_set_circle(&blank, 80.0f), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_get_shape(&blank, &shape), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_step_ellipse(&blank, &input, &untouched), GVF_DCF_STATUS_NOT_INITIALIZED);
  CHECK_STATUS(gvf_dcf_get_confinement_radius(&blank, 1, &radius), GVF_DCF_STATUS_NOT_INITIALIZED);
}

/* The wind tick: no wind is the plain tick bit for bit; a wind keeps the circle and moves the phase
 * to the lap's time share; a gale is scaled down to the bound; refusals change nothing. */
static void test_wind(void) {
  gvf_dcf_config config = default_config();
  gvf_dcf_state state, before;
  gvf_dcf_tick_output plain, windy, untouched;
  gvf_dcf_wind wind, got;
  uint32_t active = 7;
  float ratio = -1.0f;
  memset(&state, 0, sizeof state); /* compared byte for byte: the storage past the library's state too */
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 2.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, 0.3f, 1000), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_tick_output_init(&plain), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_tick_output_init(&windy), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_wind_init(&wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_wind_init(&got), GVF_DCF_STATUS_OK);
  CHECK(wind.struct_size == sizeof(gvf_dcf_wind) && wind.east_mps == 0.0f && wind.airspeed_mps == 0.0f, "wind init");
  gvf_dcf_tick_input input = input_at(70.0f, 30.0f, -4.0f, 12.0f);
  input.now_ms = 1200;
  CHECK_STATUS(gvf_dcf_step(&state, &input, &plain), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &windy), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&plain, &windy, sizeof(plain)) == 0, "no wind set: the plain tick");

  /* The bound defaults to 0: any wind is then no wind. */
  CHECK_STATUS(gvf_dcf_get_wind_bound(&state, &ratio), GVF_DCF_STATUS_OK);
  CHECK(ratio == 0.0f, "default bound %g", ratio);
  wind.east_mps = 5.0f;
  wind.airspeed_mps = 13.0f;
  CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_wind(&state, &got, &active), GVF_DCF_STATUS_OK);
  CHECK(got.east_mps == 5.0f && got.airspeed_mps == 13.0f && active == 0, "kept, inactive (%u)", (unsigned)active);
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &windy), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&plain, &windy, sizeof(plain)) == 0, "bound 0: the plain tick");
  CHECK_STATUS(gvf_dcf_set_wind_bound(&state, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_wind_bound(&state, &ratio), GVF_DCF_STATUS_OK);
  CHECK(ratio == 0.5f, "bound %g", ratio);
  CHECK_STATUS(gvf_dcf_get_wind(&state, &got, &active), GVF_DCF_STATUS_OK);
  CHECK(active == 1, "active with a bound");

  /* 5 m/s east at 13 m/s, clockwise: the phase is the polar angle; the circle of the commanded
   * radius S is centred (S / 13)(0, 5) away, across the wind, towards the north, where it flies downwind (its fast side). */
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &windy), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(windy.theta_rad, plain.theta_rad, 0.0, 0.0);
  {
    double r = windy.radius_command_m, ce = 0.0, cn = r * 5.0 / 13.0;
    float east = -1.0f, north = -1.0f;
    CHECK_CLOSE(windy.gvf.error, ((70.0 - ce) * (70.0 - ce) + (30.0 - cn) * (30.0 - cn)) / (r * r) - 1.0, 1e-6, 1e-4);
    CHECK_STATUS(gvf_dcf_get_wind_center(&state, windy.radius_command_m, &east, &north), GVF_DCF_STATUS_OK);
    CHECK_CLOSE(east, ce, 1e-4, 0.0);
    CHECK_CLOSE(north, cn, 1e-4, 1e-6);
    CHECK_STATUS(gvf_dcf_get_wind_center(&state, NAN, &east, &north), GVF_DCF_STATUS_NOT_FINITE);
    CHECK_STATUS(gvf_dcf_get_wind_center(&state, 80.0f, NULL, &north), GVF_DCF_STATUS_NULL_POINTER);
  }
  /* the disc grows with the bound: (80 + pi 10)(1 + 0.5) with one neighbour */
  {
    float disc = 0.0f;
    CHECK_STATUS(gvf_dcf_get_confinement_radius(&state, 1, &disc), GVF_DCF_STATUS_OK);
    CHECK_CLOSE(disc, (80.0 + 3.14159265 * 10.0) * 1.5, 1e-3, 1e-6);
  }
  /* A gale from the same direction is scaled down to 0.5 x 13 m/s: 6.5 m/s east. */
  {
    gvf_dcf_tick_output gale, bounded;
    CHECK_STATUS(gvf_dcf_tick_output_init(&gale), GVF_DCF_STATUS_OK);
    CHECK_STATUS(gvf_dcf_tick_output_init(&bounded), GVF_DCF_STATUS_OK);
    wind.east_mps = 50.0f;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);
    CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &gale), GVF_DCF_STATUS_OK);
    wind.east_mps = 6.5f;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);
    CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &bounded), GVF_DCF_STATUS_OK);
    CHECK_CLOSE(gale.theta_rad, bounded.theta_rad, 1e-6, 0.0);
  }
  /* No airspeed: no wind. */
  wind.airspeed_mps = 0.0f;
  CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &windy), GVF_DCF_STATUS_OK);
  CHECK(memcmp(&plain, &windy, sizeof(plain)) == 0, "no airspeed: the plain tick");
  wind.airspeed_mps = 13.0f;
  wind.east_mps = 5.0f;
  CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);

  /* Refusals: nothing changed. */
  memcpy(&before, &state, sizeof(state));
  {
    gvf_dcf_wind bad = wind;
    bad.north_mps = NAN;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &bad), GVF_DCF_STATUS_NOT_FINITE);
    bad = wind;
    bad.airspeed_mps = -1.0f;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &bad), GVF_DCF_STATUS_OUT_OF_RANGE);
    bad = wind;
    bad.east_mps = 1001.0f;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &bad), GVF_DCF_STATUS_OUT_OF_RANGE);
    bad = wind;
    bad.struct_size = 4;
    CHECK_STATUS(gvf_dcf_set_wind(&state, &bad), GVF_DCF_STATUS_STRUCT_SIZE);
    CHECK_STATUS(gvf_dcf_set_wind(&state, NULL), GVF_DCF_STATUS_NULL_POINTER);
    CHECK_STATUS(gvf_dcf_set_wind(NULL, &wind), GVF_DCF_STATUS_NULL_POINTER);
  }
  CHECK_STATUS(gvf_dcf_set_wind_bound(&state, 0.81f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_wind_bound(&state, NAN), GVF_DCF_STATUS_NOT_FINITE);
  CHECK(memcmp(&before, &state, sizeof(state)) == 0, "refused wind calls changed nothing");
  CHECK_STATUS(gvf_dcf_get_wind_bound(&state, NULL), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_get_wind(&state, &got, NULL), GVF_DCF_STATUS_NULL_POINTER);
  got.struct_size = 4;
  CHECK_STATUS(gvf_dcf_get_wind(&state, &got, &active), GVF_DCF_STATUS_STRUCT_SIZE);
  poison_sized(&untouched, sizeof(untouched), sizeof(untouched));
  input.vehicle.velocity_east_mps = NAN;
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &untouched), GVF_DCF_STATUS_NOT_FINITE);
  input.vehicle.velocity_east_mps = -4.0f;
  CHECK_STATUS(gvf_dcf_set_ellipse(&state, 160.0f, 80.0f, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_step_wind(&state, &input, &untouched), GVF_DCF_STATUS_SHAPE_MISMATCH);
  CHECK(is_poisoned_sized(&untouched, sizeof(untouched)), "refused wind ticks wrote nothing");
}

/* The on-board wind estimate: not ready on a straight line, the wind and the airspeed after most of a
 * lap of a 13 m/s aircraft circling in 5 m/s of wind, handed to gvf_dcf_set_wind as it comes. */
static void test_wind_estimator(void) {
  gvf_dcf_wind_estimator estimator;
  gvf_dcf_wind wind;
  gvf_dcf_state state;
  gvf_dcf_config config = default_config();
  uint32_t active = 0;
  const double pi = 3.14159265358979;
  CHECK_STATUS(gvf_dcf_wind_estimator_init(&estimator, GVF_DCF_WIND_DEFAULT_TAU_S), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_wind_init(&wind), GVF_DCF_STATUS_OK);
  for (int i = 0; i < 200; i++) {
    CHECK_STATUS(gvf_dcf_wind_estimator_update(&estimator, 13.0f + 3.0f, -4.0f, 0.05f), GVF_DCF_STATUS_OK);
  }
  poison_sized(&wind, sizeof(wind), sizeof(wind));
  CHECK_STATUS(gvf_dcf_wind_estimator_get(&estimator, &wind), GVF_DCF_STATUS_NOT_READY);
  CHECK(is_poisoned_sized(&wind, sizeof(wind)), "not ready: nothing written");
  CHECK_STATUS(gvf_dcf_wind_init(&wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_wind_estimator_init(&estimator, 60.0f), GVF_DCF_STATUS_OK);
  for (int i = 0; i < 20 * 60; i++) {
    double heading = 2.0 * pi * (double)i * 0.05 / 40.0;
    float ve = (float)(13.0 * cos(heading) + 3.0), vn = (float)(13.0 * sin(heading) - 4.0);
    CHECK_STATUS(gvf_dcf_wind_estimator_update(&estimator, ve, vn, 0.05f), GVF_DCF_STATUS_OK);
  }
  CHECK_STATUS(gvf_dcf_wind_estimator_get(&estimator, &wind), GVF_DCF_STATUS_OK);
  CHECK_CLOSE(wind.east_mps, 3.0, 0.05, 0.0);
  CHECK_CLOSE(wind.north_mps, -4.0, 0.05, 0.0);
  CHECK_CLOSE(wind.airspeed_mps, 13.0, 0.05, 0.0);
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_wind_bound(&state, 0.5f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_set_wind(&state, &wind), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_wind(&state, &wind, &active), GVF_DCF_STATUS_OK);
  CHECK(active == 1, "the estimate flies");
  /* Refusals. */
  CHECK_STATUS(gvf_dcf_wind_estimator_init(&estimator, 0.5f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_wind_estimator_init(&estimator, NAN), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_wind_estimator_init(NULL, 60.0f), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_wind_estimator_update(&estimator, NAN, 0.0f, 0.05f), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_wind_estimator_update(&estimator, 0.0f, 0.0f, 0.0f), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_wind_estimator_update(&estimator, 2000.0f, 0.0f, 0.05f), GVF_DCF_STATUS_OUT_OF_RANGE);
  CHECK_STATUS(gvf_dcf_wind_estimator_update(NULL, 0.0f, 0.0f, 0.05f), GVF_DCF_STATUS_NULL_POINTER);
  CHECK_STATUS(gvf_dcf_wind_estimator_get(&estimator, NULL), GVF_DCF_STATUS_NULL_POINTER);
  wind.struct_size = 4;
  CHECK_STATUS(gvf_dcf_wind_estimator_get(&estimator, &wind), GVF_DCF_STATUS_STRUCT_SIZE);
}

/* The link: a configured latency ages phases; the gate keeps out a late phase, twice, then takes it. */
static void test_link(void) {
  gvf_dcf_config config = default_config();
  gvf_dcf_state state;
  gvf_dcf_neighbor_info info;
  uint32_t latency = 1;
  float gate = -1.0f;
  CHECK_STATUS(gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_register_neighbor(&state, 2, 0.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_link(&state, &latency, &gate), GVF_DCF_STATUS_OK);
  CHECK(latency == 0 && gate == 0.0f, "link defaults %u %g", (unsigned)latency, gate);
  CHECK_STATUS(gvf_dcf_set_link(&state, 200, 0.1f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_link(&state, &latency, &gate), GVF_DCF_STATUS_OK);
  CHECK(latency == 200 && gate == 0.1f, "link %u %g", (unsigned)latency, gate);
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 2, 1.0f, 1000, 13.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 1000, &info), GVF_DCF_STATUS_OK);
  CHECK(info.age_ms == 200, "aged by the latency: %u", (unsigned)info.age_ms);
  /* 0.5 s later on time (clockwise at 13 m/s on 80 m: -0.1625 rad/s), then one 2 s late. */
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 2, 1.0f - 0.1625f * 0.5f, 1500, 13.0f), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 2, 1.0f + 0.1625f * 1.5f, 2000, 13.0f), GVF_DCF_STATUS_PHASE_GATED);
  CHECK_STATUS(gvf_dcf_get_neighbor(&state, 0, 2000, &info), GVF_DCF_STATUS_OK);
  CHECK(info.age_ms == 700, "the record stays: age %u", (unsigned)info.age_ms);
  CHECK_CLOSE(info.theta_rad, 1.0 - 0.1625 * 0.5, 1e-6, 0.0);
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 2, 1.0f + 0.1625f * 1.5f, 2000, 13.0f), GVF_DCF_STATUS_PHASE_GATED);
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 2, 1.0f + 0.1625f * 1.5f, 2000, 13.0f), GVF_DCF_STATUS_OK);
  /* The plain receive never gates. */
  CHECK_STATUS(gvf_dcf_receive_phase(&state, 2, -2.0f, 2100), GVF_DCF_STATUS_OK);
  CHECK_STATUS(gvf_dcf_receive_phase_gated(&state, 9, 0.0f, 2100, 13.0f), GVF_DCF_STATUS_UNKNOWN_NEIGHBOR);
  /* Refusals: above the timeout or GVF_DCF_MAX_LATENCY_MS, a gate outside [0, pi], NaN. */
  CHECK_STATUS(gvf_dcf_set_link(&state, 1501, 0.1f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_link(&state, 100, 3.2f), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_set_link(&state, 100, NAN), GVF_DCF_STATUS_NOT_FINITE);
  CHECK_STATUS(gvf_dcf_get_link(&state, &latency, NULL), GVF_DCF_STATUS_NULL_POINTER);
  config.timeout_ms = 150;
  CHECK_STATUS(gvf_dcf_set_config(&state, &config), GVF_DCF_STATUS_INVALID_CONFIG);
  CHECK_STATUS(gvf_dcf_get_link(&state, &latency, &gate), GVF_DCF_STATUS_OK);
  CHECK(latency == 200 && gate == 0.1f, "kept: %u %g", (unsigned)latency, gate);
}
