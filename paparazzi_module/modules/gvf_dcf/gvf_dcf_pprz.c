/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_pprz.c
 *
 * Paparazzi glue of the gvf_dcf Rust library, for fixed-wing aircraft and rovers. Every navigation
 * tick `distributed_circular()` reads the state estimate, hands plain values to `gvf_dcf_step()` and, in
 * AUTO2 only, flies the command it returns: the roll set point of a fixed-wing aircraft, the turn rate
 * a rover's steering follows. All the mathematics is in the library; this file only moves data between
 * Paparazzi and the library.
 *
 * One file for both GVF layouts of Paparazzi, chosen at compile time from the headers of the modules
 * the aircraft loads (generated/modules.h includes them; nothing for the user to set):
 *  - gvf_common with its low-level control (gvf_low_level_control_2D, gvf_c_ctrl, gvf_c_params.k_roll:
 *    Paparazzi since the 2025 GVF refactor, where the GVF module is gvf_classic): the command is flown
 *    through it, as the GVF module's own trajectories are, and gvf_c_ctrl.omega and gvf_c_info stay
 *    current;
 *  - gvf_common without it (the older layout, GVF module gvf_module): the glue flies the library's roll
 *    set point itself and keeps gvf_c_omega.omega and gvf_c_info current;
 *  - no gvf_common (a fixed-wing aircraft without any GVF module): the library's roll set point.
 * When a GVF module is loaded (gvf_module or gvf_classic: gvf.h and the ellipse header among the
 * loaded headers), the formation flies its direction and ellipse gains, as upstream's DCF does.
 */

/* the header beside this file: found both in a Paparazzi tree (sw/airborne/modules/gvf_dcf/) and out of
 * tree (PAPARAZZI_MODULES_PATH/modules/gvf_dcf/) */
#include "gvf_dcf_pprz.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "generated/airframe.h"
/* the headers of every module the aircraft loads: which GVF layout the tree has, and whether a GVF
 * module is loaded (their include guards GVF_COMMON_H, GVF_H, GVF_ELLIPSE_H) */
#include "generated/modules.h"
#include "state.h"
#include "autopilot.h"
#include "mcu_periph/sys_time.h"
#include "modules/datalink/downlink.h"
#include "pprzlink/dl_protocol.h"

#if defined(ROVER_FIRMWARE)
#include "firmwares/rover/navigation.h"
#elif defined(FIXEDWING_FIRMWARE)
#include "firmwares/fixedwing/stabilization/stabilization_attitude.h"
#include "firmwares/fixedwing/autopilot_firmware.h"
#include "modules/nav/common_nav.h"
#else
#error "gvf_dcf: the module flies fixed-wing aircraft (firmware fixedwing) and rovers (firmware rover)"
#endif

/* gvf_common's low-level control (Paparazzi's GVF layout since 2025) defines gvf_setNavMode; the
 * older gvf_common holds the command only (gvf_c_omega). */
#if defined(GVF_COMMON_H) && defined(gvf_setNavMode)
#define GVF_DCF_LOW_LEVEL_IN_GVF_COMMON 1
#else
#define GVF_DCF_LOW_LEVEL_IN_GVF_COMMON 0
#endif
#if defined(GVF_H) && defined(GVF_ELLIPSE_H)
#define GVF_DCF_FOLLOWS_GVF_MODULE 1
#else
#define GVF_DCF_FOLLOWS_GVF_MODULE 0
#endif

#if defined(ROVER_FIRMWARE)
#if !defined(GVF_COMMON_H)
#error "gvf_dcf: a rover's steering reads its turn rate from gvf_common: add the module gvf_common to the airframe"
#endif
/* the rover airframe's AUTOPILOT section names its AUTO2 mode (upstream's rover examples: AP_MODE_NAV) */
#ifdef MODE_AUTO2
#define GVF_DCF_AUTO2 MODE_AUTO2
#else
#define GVF_DCF_AUTO2 AP_MODE_NAV
#endif
#else
#define GVF_DCF_AUTO2 AP_MODE_AUTO2
#endif

/* Airframe defines (section prefix DCF_), upstream names and defaults. */
#ifndef DCF_MAX_NEIGHBORS
#define DCF_MAX_NEIGHBORS 4
#endif
#if DCF_MAX_NEIGHBORS > GVF_DCF_MAX_NEIGHBORS
#error "DCF_MAX_NEIGHBORS exceeds the library's GVF_DCF_MAX_NEIGHBORS"
#endif

#ifndef DCF_GAIN_K
#define DCF_GAIN_K 10.f
#endif

#ifndef DCF_RADIUS
#define DCF_RADIUS 80.f
#endif

#ifndef DCF_TIMEOUT
#define DCF_TIMEOUT 1500
#endif

/* upstream documents DCF_BROAD_TIME but reads DCF_BROADTIME: accept both */
#if !defined(DCF_BROADTIME) && defined(DCF_BROAD_TIME)
#define DCF_BROADTIME DCF_BROAD_TIME
#endif
#ifndef DCF_BROADTIME
#define DCF_BROADTIME 200
#endif

/* GVF gains and direction of the tracker */
#ifndef DCF_KE
#define DCF_KE 1.f
#endif

#ifndef DCF_KN
#define DCF_KN 1.f
#endif

#ifndef DCF_S
#define DCF_S 1
#endif

/* Roll limit inside the library [rad]; the glue also bounds with h_ctl_roll_max_setpoint. */
#ifndef DCF_ROLL_MAX
#define DCF_ROLL_MAX GVF_DCF_MAX_ROLL_RAD
#endif

/* 1: predict neighbour phases forward by their age, 0: use them as received (upstream) */
#ifndef DCF_PREDICT_PHASE
#define DCF_PREDICT_PHASE 1
#endif

/* What the circle formation knows of the wind (gvf_dcf_step_wind): 0 none (gvf_dcf_step, upstream's
 * law), 1 Paparazzi's state (stateGetHorizontalWindspeed_f and stateGetAirspeed_f: a wind estimator
 * or air-data module must fill them), 2 the library's on-board estimate from the ground velocity */
#ifndef DCF_WIND_SOURCE
#define DCF_WIND_SOURCE 0
#endif

/* strongest wind accounted for, as a share of the airspeed (a stronger one is scaled down to it) */
#ifndef DCF_WIND_RATIO_MAX
#define DCF_WIND_RATIO_MAX 0.5f
#endif

/* time constant of the on-board wind estimate [s] */
#ifndef DCF_WIND_TAU
#define DCF_WIND_TAU GVF_DCF_WIND_DEFAULT_TAU_S
#endif

/* the link's latency: a DCF_THETA was measured this long before it arrived [ms] */
#ifndef DCF_LINK_LATENCY
#define DCF_LINK_LATENCY 0
#endif

/* a DCF_THETA further than this from its prediction (late or reordered) is kept out; 0 turns the gate
 * off [rad] */
#ifndef DCF_PHASE_GATE
#define DCF_PHASE_GATE 0.35f
#endif

/* the wind handed to the library at most this often (its phase is computed once per change) [ms] */
#define GVF_DCF_WIND_PERIOD_MS 1000

/* Send the GVF telemetry message while one of the module's flight-plan functions flies (as the GVF
 * module does for its own trajectories: both stay silent when the other one flies). */
#ifndef DCF_SEND_GVF_TELEMETRY
#define DCF_SEND_GVF_TELEMETRY TRUE
#endif

/* GVF telemetry is sent only this long after a flight-plan function of the module ran [ms] */
#define GVF_DCF_GVF_TELEMETRY_WINDOW_MS 200

/* GVF telemetry: trajectory kind of an ellipse (upstream GVF numbering) */
#define GVF_DCF_TRAJ_ELLIPSE 1

/* A rover's course is its heading (psi), whatever its speed: below this speed the glue hands the
 * library this speed along the heading, so that the course stays defined when it stops [m/s] */
#ifndef DCF_ROVER_MIN_SPEED
#define DCF_ROVER_MIN_SPEED 0.1f
#endif

#define GVF_DCF_DECIDEG_PER_RAD (1800.f / 3.14159265358979f)

struct GvfDcfControl dcf_control;
struct GvfDcfPprz gvf_dcf_pprz;
struct gvf_dcf_state gvf_dcf_pprz_state;
struct gvf_dcf_tick_output gvf_dcf_pprz_last;

/* what the GVF telemetry shows: the last orbit any of the flight-plan functions flew */
static struct gvf_dcf_gvf_output gvf_last;
static float gvf_last_p[5];

/* The circle's radius [m]: dcf_control.radius, kept while an ellipse flies (whose size is the flight
 * plan's), applied when distributed_circular() flies again. */
static float circle_radius_m;
/* The last ellipse distributed_elliptical() asked for and whether the library refused it (a refusal
 * is reported once per request, not every tick). */
static float ellipse_request[3];
static bool ellipse_requested;
static bool ellipse_refused;

static uint32_t last_broadcast_ms;
/* the on-board wind estimate (DCF_WIND_SOURCE 2), fed every formation tick */
static struct gvf_dcf_wind_estimator wind_estimator;
static uint32_t last_estimate_ms;
static bool estimate_started;
static uint32_t last_wind_ms;
static bool wind_started;
/* whether a flight-plan function of the module has flown since init (GVF telemetry) */
static bool gvf_flown;
static bool broadcast_started;

/* ---------------------------------------------------------------- helpers */

static size_t append(char *dst, size_t len, size_t cap, const char *src)
{
  while (*src != '\0' && len + 1 < cap) {
    dst[len++] = *src++;
  }
  dst[len] = '\0';
  return len;
}

/* Tell the ground, with an INFO_MSG, that the library refused something. */
static void report_refusal(const char *what, gvf_dcf_status status)
{
  char text[96];
  size_t len = 0;
  gvf_dcf_pprz.last_refusal = status;
  len = append(text, len, sizeof(text), "gvf_dcf: ");
  len = append(text, len, sizeof(text), what);
  len = append(text, len, sizeof(text), " refused: ");
  len = append(text, len, sizeof(text), gvf_dcf_status_name(status));
  pprz_msg_send_INFO_MSG(&(DefaultChannel).trans_tx, &(DefaultDevice).device, AC_ID,
                         (uint8_t)len, text);
}

/* The shape the library's state flies (GVF_DCF_SHAPE_CIRCLE or GVF_DCF_SHAPE_ELLIPSE): whatever the
 * last change it accepted made it. */
static uint32_t flying_shape(void)
{
  uint32_t shape = GVF_DCF_SHAPE_CIRCLE;
  (void)gvf_dcf_get_shape(&gvf_dcf_pprz_state, &shape);
  return shape;
}

/* Make the GCS-visible tunables mirror the library's configuration. */
static void settings_from_config(void)
{
  struct gvf_dcf_config config;
  gvf_dcf_config_default(&config);
  if (gvf_dcf_get_config(&gvf_dcf_pprz_state, &config) != GVF_DCF_STATUS_OK) {
    return;
  }
  if (flying_shape() == GVF_DCF_SHAPE_CIRCLE) {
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
  {
    uint32_t latency_ms = 0;
    float gate_rad = 0.f;
    if (gvf_dcf_get_link(&gvf_dcf_pprz_state, &latency_ms, &gate_rad) == GVF_DCF_STATUS_OK) {
      dcf_control.latency = latency_ms > UINT16_MAX ? UINT16_MAX : (uint16_t)latency_ms;
      dcf_control.gate = gate_rad;
    }
  }
}

/* Initialises `config` (struct_size included) and fills it with the library's current
 * configuration, or leaves the defaults if the library refuses (a refused get_config writes nothing). */
static void current_config(struct gvf_dcf_config *config)
{
  gvf_dcf_config_default(config);
  (void)gvf_dcf_get_config(&gvf_dcf_pprz_state, config);
}

/* Hand a changed configuration to the library; on refusal report it and keep the previous one. */
static void apply_config(const struct gvf_dcf_config *config, const char *what)
{
  gvf_dcf_status status = gvf_dcf_set_config(&gvf_dcf_pprz_state, config);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_settings++;
    report_refusal(what, status);
  }
  settings_from_config();
}

/* Bitwise equality: a NaN gain the library refused once must compare equal to itself. */
static bool same_float(float a, float b)
{
  return memcmp(&a, &b, sizeof(a)) == 0;
}

/* With the GVF module loaded, fly its direction and ellipse gains. A set the library refuses is
 * reported once (not every tick) and the previous configuration stays. */
static void follow_gvf_module(void)
{
#if GVF_DCF_FOLLOWS_GVF_MODULE
  static float refused_ke, refused_kn;
  static int8_t refused_s;
  static bool refused;
  struct gvf_dcf_config config;
  gvf_dcf_status status;

  current_config(&config);
  if (config.gain_ke == gvf_ellipse_par.ke && config.gain_kn == gvf_ellipse_par.kn &&
      config.direction == gvf_control.s) {
    return;
  }
  if (refused && same_float(refused_ke, gvf_ellipse_par.ke) &&
      same_float(refused_kn, gvf_ellipse_par.kn) && refused_s == gvf_control.s) {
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
    gvf_dcf_pprz.refused_settings++;
    report_refusal("GVF module gains", status);
  }
  settings_from_config();
#endif
}

static void read_vehicle(struct gvf_dcf_vehicle *vehicle)
{
  struct EnuCoor_f *pos = stateGetPositionEnu_f();
  struct FloatEulers *att = stateGetNedToBodyEulers_f();
  vehicle->position_east_m = pos->x;
  vehicle->position_north_m = pos->y;
#if defined(ROVER_FIRMWARE)
  {
    /* a rover drives where it points: its course is its heading (as gvf_common takes it), which stays
     * meaningful when it is slow or stopped, where the direction of the ground velocity is noise */
    float speed = stateGetHorizontalSpeedNorm_f();
    if (!(speed >= DCF_ROVER_MIN_SPEED)) {
      speed = DCF_ROVER_MIN_SPEED;
    }
    vehicle->velocity_east_mps = speed * sinf(att->psi);
    vehicle->velocity_north_mps = speed * cosf(att->psi);
  }
#else
  {
    struct EnuCoor_f *vel = stateGetSpeedEnu_f();
    vehicle->velocity_east_mps = vel->x;
    vehicle->velocity_north_mps = vel->y;
  }
#endif
  vehicle->pitch_rad = att->theta;
}

static void gvf_params(struct gvf_dcf_gvf_params *params)
{
  struct gvf_dcf_config config;
  current_config(&config);
  gvf_dcf_gvf_params_default(params);
  params->gain_ke = config.gain_ke;
  params->gain_kn = config.gain_kn;
  params->direction = config.direction;
  params->roll_max_rad = config.roll_max_rad;
}

/* Flies the tracker's command in AUTO2 and keeps gvf_common's command and information current in every
 * mode (as the GVF module's trajectories do). `kappa` is the curvature of the orbit flown, as gvf_common
 * holds it [1/m]. Returns whether the autopilot is in AUTO2. */
static bool fly(const struct gvf_dcf_gvf_output *gvf, float kappa)
{
  bool auto2 = autopilot_get_mode() == GVF_DCF_AUTO2;
#if defined(GVF_COMMON_H)
  gvf_c_info.kappa = kappa;
  gvf_c_info.ori_err = gvf->heading_error;
#else
  (void)kappa;
#endif
#if GVF_DCF_LOW_LEVEL_IN_GVF_COMMON
  /* gvf_common flies the turn rate: a fixed-wing aircraft's roll -k_roll atan(omega v / g / cos theta)
   * bounded by h_ctl_roll_max_setpoint in AUTO2, a rover's steering through gvf_c_ctrl.omega */
  gvf_low_level_control_2D(gvf->omega_rad_s);
#if defined(ROVER_FIRMWARE)
  if (auto2) {
    gvf_setNavMode(GVF_MODE_CIRCLE);
  }
#endif
#else
#if defined(GVF_COMMON_H)
  gvf_c_omega.omega = gvf->omega_rad_s;
#endif
#if defined(ROVER_FIRMWARE)
  if (auto2) {
    nav.mode = NAV_MODE_CIRCLE;
  }
#else
  if (auto2) {
    float roll_setpoint = gvf->roll_setpoint_rad;
    BoundAbs(roll_setpoint, h_ctl_roll_max_setpoint);
    h_ctl_roll_setpoint = roll_setpoint;
    lateral_mode = LATERAL_MODE_ROLL;
  }
#endif
#endif
  return auto2;
}

/* The curvature of a circle of radius `radius_m` flown as gvf_classic computes it from the level set's
 * gradient and Hessian (negative whatever the direction) [1/m]. */
static float circle_kappa(float radius_m)
{
  return radius_m > (float)GVF_DCF_EPSILON ? -1.f / radius_m : 0.f;
}

static void remember_ellipse(const struct gvf_dcf_gvf_output *out, float xc, float yc, float a,
                             float b, float alpha)
{
  gvf_last = *out;
  gvf_flown = true;
  gvf_dcf_pprz.last_flown_ms = get_sys_time_msec();
  gvf_last_p[0] = xc;
  gvf_last_p[1] = yc;
  gvf_last_p[2] = a;
  gvf_last_p[3] = b;
  gvf_last_p[4] = alpha;
}

/* Send our phase to every registered neighbour (pprzlink v2: receiver = neighbour id). */
static void broadcast_theta(float theta, uint32_t now_ms)
{
  uint32_t i;
  for (i = 0; i < GVF_DCF_MAX_NEIGHBORS; i++) {
    struct gvf_dcf_neighbor_info info;
    gvf_dcf_neighbor_info_init(&info);
    if (gvf_dcf_get_neighbor(&gvf_dcf_pprz_state, i, now_ms, &info) != GVF_DCF_STATUS_OK) {
      continue;
    }
    struct pprzlink_msg msg;
    msg.trans = &(DefaultChannel).trans_tx;
    msg.dev = &(DefaultDevice).device;
    msg.sender_id = AC_ID;
    msg.receiver_id = info.id;
    msg.component_id = 0;
    pprzlink_msg_send_DCF_THETA(&msg, &theta);
  }
}

/* ---------------------------------------------------------------- telemetry */

#if PERIODIC_TELEMETRY
#include "modules/datalink/telemetry.h"

/* Saturating conversion to int16 (NaN gives 0). */
static int16_t clamp_int16(float v)
{
  if (!(v == v)) {
    return 0;
  }
  if (v >= (float)INT16_MAX) {
    return INT16_MAX;
  }
  if (v <= (float)INT16_MIN) {
    return INT16_MIN;
  }
  return (int16_t)(v < 0.f ? v - 0.5f : v + 0.5f);
}

static int16_t rad_to_decideg(float rad)
{
  return clamp_int16(rad * GVF_DCF_DECIDEG_PER_RAD);
}

static void send_dcf(struct transport_tx *trans, struct link_device *dev)
{
  int16_t table[4 * GVF_DCF_MAX_NEIGHBORS];
  int16_t errors[GVF_DCF_MAX_NEIGHBORS];
  struct gvf_dcf_config config;
  uint32_t now_ms = get_sys_time_msec();
  uint32_t i, slots;

  current_config(&config);
  slots = config.max_neighbors;
  if (slots > GVF_DCF_MAX_NEIGHBORS) {
    slots = GVF_DCF_MAX_NEIGHBORS;
  }
  for (i = 0; i < slots; i++) {
    struct gvf_dcf_neighbor_info info;
    gvf_dcf_neighbor_info_init(&info);
    if (gvf_dcf_get_neighbor(&gvf_dcf_pprz_state, i, now_ms, &info) == GVF_DCF_STATUS_OK) {
      table[4 * i] = info.id;
      table[4 * i + 1] = rad_to_decideg(info.theta_rad);
      table[4 * i + 2] = rad_to_decideg(info.sigma_rad);
      table[4 * i + 3] = info.age_ms > (uint32_t)INT16_MAX ? INT16_MAX : (int16_t)info.age_ms;
      errors[i] = rad_to_decideg(gvf_dcf_pprz_last.neighbor_error_rad[i]);
    } else {
      /* free slot, as upstream: id -1 */
      table[4 * i] = -1;
      table[4 * i + 1] = 0;
      table[4 * i + 2] = 0;
      table[4 * i + 3] = 0;
      errors[i] = 0;
    }
  }
  pprz_msg_send_DCF(trans, dev, AC_ID, (uint8_t)(4 * slots), table, (uint8_t)slots, errors);
}

#if DCF_SEND_GVF_TELEMETRY
/* pprzlink's GVF message has 5 fields up to pprzlink 2025-05 and 10 since (error_n, n_norm,
 * t_norm, omega_d, omega added); the generated header of the newer one has the DL_GVF_omega_d
 * getter. */
static void send_gvf(struct transport_tx *trans, struct link_device *dev)
{
  struct gvf_dcf_config config;
  uint8_t traj = GVF_DCF_TRAJ_ELLIPSE;
  int8_t s;
  float ke;
  if (!gvf_flown ||
      (uint32_t)(get_sys_time_msec() - gvf_dcf_pprz.last_flown_ms) > GVF_DCF_GVF_TELEMETRY_WINDOW_MS) {
    return;
  }
  current_config(&config);
  s = (int8_t)config.direction;
  ke = config.gain_ke;
#ifdef DL_GVF_omega_d
  pprz_msg_send_GVF(trans, dev, AC_ID, &gvf_last.error, &traj, &s, &ke, 5, gvf_last_p,
                    &gvf_last.heading_error, &gvf_last.n_norm, &gvf_last.t_norm,
                    &gvf_last.omega_d_rad_s, &gvf_last.omega_rad_s);
#else
  pprz_msg_send_GVF(trans, dev, AC_ID, &gvf_last.error, &traj, &s, &ke, 5, gvf_last_p);
#endif
}
#endif
#endif /* PERIODIC_TELEMETRY */

/* ---------------------------------------------------------------- init */

void gvf_dcf_pprz_init(void)
{
  struct gvf_dcf_config config;
  gvf_dcf_status status;

  memset(&gvf_dcf_pprz, 0, sizeof(gvf_dcf_pprz));
  memset(&dcf_control, 0, sizeof(dcf_control));
  /* the kept outputs: zero values and a valid struct_size (copies of library outputs keep it) */
  gvf_dcf_tick_output_init(&gvf_dcf_pprz_last);
  gvf_dcf_gvf_output_init(&gvf_last);
  memset(gvf_last_p, 0, sizeof(gvf_last_p));
  broadcast_started = false;
  gvf_flown = false;
  ellipse_requested = false;
  ellipse_refused = false;
  last_broadcast_ms = 0;

  gvf_dcf_config_default(&config);
  config.radius_m = DCF_RADIUS;
  config.gain_k = DCF_GAIN_K;
  config.gain_ke = DCF_KE;
  config.gain_kn = DCF_KN;
  config.direction = DCF_S;
  config.roll_max_rad = DCF_ROLL_MAX;
  config.timeout_ms = DCF_TIMEOUT;
  config.max_neighbors = DCF_MAX_NEIGHBORS;
  config.predict_phase = DCF_PREDICT_PHASE;

  status = gvf_dcf_init(&gvf_dcf_pprz_state, AC_ID, &config);
  if (status != GVF_DCF_STATUS_OK) {
    /* an airframe value out of range: fly the library defaults and say so */
    gvf_dcf_pprz.refused_settings++;
    report_refusal("airframe DCF config", status);
    gvf_dcf_config_default(&config);
    gvf_dcf_init(&gvf_dcf_pprz_state, AC_ID, &config);
  }
  circle_radius_m = config.radius_m;
  dcf_control.broadtime = DCF_BROADTIME;

  estimate_started = false;
  wind_started = false;
  last_estimate_ms = 0;
  last_wind_ms = 0;
  if (gvf_dcf_wind_estimator_init(&wind_estimator, DCF_WIND_TAU) != GVF_DCF_STATUS_OK) {
    report_refusal("airframe DCF_WIND_TAU", GVF_DCF_STATUS_INVALID_CONFIG);
    gvf_dcf_wind_estimator_init(&wind_estimator, GVF_DCF_WIND_DEFAULT_TAU_S);
  }
  status = gvf_dcf_set_wind_bound(&gvf_dcf_pprz_state, DCF_WIND_RATIO_MAX);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_settings++;
    report_refusal("airframe DCF_WIND_RATIO_MAX", status);
  }
  status = gvf_dcf_set_link(&gvf_dcf_pprz_state, DCF_LINK_LATENCY, DCF_PHASE_GATE);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_settings++;
    report_refusal("airframe DCF_LINK_LATENCY/DCF_PHASE_GATE", status);
  }
  dcf_control.wind_source = DCF_WIND_SOURCE;
  gvf_dcf_pprz.step_status = GVF_DCF_STATUS_OK;
  gvf_dcf_pprz.radius_cmd = config.radius_m;
  settings_from_config();

#if PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_DCF, send_dcf);
#if DCF_SEND_GVF_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_GVF, send_gvf);
#endif
#endif
}

/* ---------------------------------------------------------------- flight plan */

/* Bitwise equality of three floats (a NaN request compares equal to itself). */
static bool same_request(const float *a, float x, float y, float z)
{
  return same_float(a[0], x) && same_float(a[1], y) && same_float(a[2], z);
}

/* Makes the library forget the wind (the gate predicts at the plain tick's rate again) and hands the
 * wind over at the next wind tick. */
static void forget_wind(void)
{
  struct gvf_dcf_wind wind;
  gvf_dcf_wind_init(&wind);
  (void)gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  gvf_dcf_pprz.wind_active = false;
  wind_started = false;
}

/* Feeds the on-board wind estimate (DCF_WIND_SOURCE 2) with the ground velocity, and hands the wind of
 * dcf_control.wind_source to the library once a second. Returns whether the wind tick flies (a wind
 * source is chosen and the library accounts for its wind): the aircraft without a wind use the plain
 * tick. Ellipses are flown without the wind. */
static bool follow_wind(const struct gvf_dcf_vehicle *vehicle, uint32_t now_ms)
{
  struct gvf_dcf_wind wind;
  uint32_t active = 0;
  gvf_dcf_status status = GVF_DCF_STATUS_OK;

  if (dcf_control.wind_source == 2) {
    uint32_t dt_ms = now_ms - last_estimate_ms;
    if (estimate_started && dt_ms > 0 && dt_ms <= 1000) {
      (void)gvf_dcf_wind_estimator_update(&wind_estimator, vehicle->velocity_east_mps,
                                          vehicle->velocity_north_mps, (float)dt_ms * 0.001f);
    }
    estimate_started = true;
    last_estimate_ms = now_ms;
  }
  if (dcf_control.wind_source == 0) {
    if (gvf_dcf_pprz.wind_active) {
      forget_wind();
    }
    return false;
  }
  if (wind_started && (uint32_t)(now_ms - last_wind_ms) < GVF_DCF_WIND_PERIOD_MS) {
    return gvf_dcf_pprz.wind_active;
  }
  wind_started = true;
  last_wind_ms = now_ms;
  gvf_dcf_wind_init(&wind);
  if (dcf_control.wind_source == 1) {
    struct FloatVect2 *w = stateGetHorizontalWindspeed_f(); /* x north, y east */
    float airspeed = stateGetAirspeed_f();
    wind.east_mps = w->y;
    wind.north_mps = w->x;
    if (!(airspeed >= 1.f)) {
      /* no airspeed sensor: the air velocity is the ground velocity less the wind */
      float ae = vehicle->velocity_east_mps - wind.east_mps, an = vehicle->velocity_north_mps - wind.north_mps;
      airspeed = sqrtf(ae * ae + an * an);
    }
    wind.airspeed_mps = airspeed;
  } else {
    status = gvf_dcf_wind_estimator_get(&wind_estimator, &wind);
  }
  if (status == GVF_DCF_STATUS_OK) {
    status = gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  }
  if (status != GVF_DCF_STATUS_OK) {
    /* not ready, or a wind the library refuses (NaN from a sensor): fly without it */
    gvf_dcf_wind_init(&wind);
    (void)gvf_dcf_set_wind(&gvf_dcf_pprz_state, &wind);
  }
  gvf_dcf_pprz.wind_status = status;
  (void)gvf_dcf_get_wind(&gvf_dcf_pprz_state, &wind, &active);
  gvf_dcf_pprz.wind_east = wind.east_mps;
  gvf_dcf_pprz.wind_north = wind.north_mps;
  gvf_dcf_pprz.airspeed = wind.airspeed_mps;
  gvf_dcf_pprz.wind_active = active != 0;
  return gvf_dcf_pprz.wind_active;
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
  follow_gvf_module();
  read_vehicle(&input.vehicle);
  input.center_east_m = WaypointX(wp);
  input.center_north_m = WaypointY(wp);
  input.now_ms = get_sys_time_msec();

  if (flying_shape() == GVF_DCF_SHAPE_ELLIPSE) {
    if (gvf_dcf_pprz.wind_active) {
      /* ellipses fly without the wind: the gate must not predict at the wind tick's rate */
      forget_wind();
    }
    status = gvf_dcf_step_ellipse(&gvf_dcf_pprz_state, &input, &output);
    on_ellipse = true;
    aspect = gvf_dcf_pprz.ellipse_b / gvf_dcf_pprz.ellipse_a;
    alpha = gvf_dcf_pprz.ellipse_alpha;
  } else if (follow_wind(&input.vehicle, input.now_ms)) {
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
    (void)gvf_dcf_get_wind_center(&gvf_dcf_pprz_state, output.radius_command_m, &shift_east, &shift_north);
  }
  remember_ellipse(&output.gvf, input.center_east_m + shift_east, input.center_north_m + shift_north,
                   output.radius_command_m, aspect * output.radius_command_m, alpha);

  /* the curvature of the commanded circle; an ellipse's varies along it, and the library does not
   * export the level set's curvature at the aircraft: 0 there */
  if (fly(&output.gvf, on_ellipse ? 0.f : circle_kappa(output.radius_command_m))) {
    if (!broadcast_started || (uint32_t)(input.now_ms - last_broadcast_ms) >= dcf_control.broadtime) {
      broadcast_started = true;
      last_broadcast_ms = input.now_ms;
      broadcast_theta(output.theta_rad, input.now_ms);
    }
  }
}

bool distributed_circular(uint8_t wp)
{
  if (flying_shape() != GVF_DCF_SHAPE_CIRCLE) {
    /* back from an ellipse: the circle of dcf_control.radius (refused: the ellipse goes on) */
    gvf_dcf_status status = gvf_dcf_set_circle(&gvf_dcf_pprz_state, circle_radius_m);
    if (status != GVF_DCF_STATUS_OK) {
      gvf_dcf_pprz.refused_settings++;
      report_refusal("circle", status);
    } else {
      ellipse_requested = false;
    }
    settings_from_config();
  }
  formation_tick(wp);
  return true;
}

bool distributed_elliptical(uint8_t wp, float a, float b, float alpha)
{
  if (flying_shape() != GVF_DCF_SHAPE_ELLIPSE || !ellipse_requested || !same_request(ellipse_request, a, b, alpha)) {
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
        gvf_dcf_pprz.refused_settings++;
        report_refusal("ellipse", status);
      } else {
        gvf_dcf_pprz.ellipse_a = a;
        gvf_dcf_pprz.ellipse_b = b;
        gvf_dcf_pprz.ellipse_alpha = alpha;
      }
      settings_from_config();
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
  follow_gvf_module();
  gvf_params(&params);
  read_vehicle(&vehicle);
  status = gvf_dcf_gvf_circle(&params, xc, yc, radius, &vehicle, &output);
  gvf_dcf_pprz.step_status = status;
  if (status != GVF_DCF_STATUS_OK && status != GVF_DCF_STATUS_DEGENERATE) {
    gvf_dcf_pprz.step_failures++;
    return true;
  }
  remember_ellipse(&output, xc, yc, radius, radius, 0.f);
  (void)fly(&output, circle_kappa(radius));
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
  follow_gvf_module();
  gvf_params(&params);
  read_vehicle(&vehicle);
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
  remember_ellipse(&output, ellipse.center_east_m, ellipse.center_north_m, a, b, alpha);
  (void)fly(&output, 0.f); /* an ellipse's curvature varies along it: 0, as on the formation's */
  return true;
}

/* ---------------------------------------------------------------- datalink */

void gvf_dcf_pprz_parse_reg_table(uint8_t *buf)
{
  uint8_t ac_id = DL_DCF_REG_TABLE_ac_id(buf);
  uint8_t nei_id = DL_DCF_REG_TABLE_nei_id(buf);
  int16_t sigma = DL_DCF_REG_TABLE_desired_sigma(buf);
  gvf_dcf_status status = gvf_dcf_handle_reg_table(&gvf_dcf_pprz_state, ac_id, nei_id, sigma);

  if (status == GVF_DCF_STATUS_NOT_ADDRESSED) {
    return;
  }
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_registrations++;
    report_refusal("DCF_REG_TABLE", status);
    return;
  }
  if (nei_id == 0) {
    /* table cleared: forget the errors of the slots that went away */
    memset(gvf_dcf_pprz_last.neighbor_error_rad, 0, sizeof(gvf_dcf_pprz_last.neighbor_error_rad));
  }
}

void gvf_dcf_pprz_parse_theta(uint8_t *buf)
{
  uint8_t sender = SenderIdOfPprzMsg(buf);
  float theta = DL_DCF_THETA_theta(buf);
  /* the gate predicts at the ground speed (the library takes the wind phase's rate while a wind is set) */
  float speed = stateGetHorizontalSpeedNorm_f();
  gvf_dcf_status status =
      gvf_dcf_receive_phase_gated(&gvf_dcf_pprz_state, sender, theta, get_sys_time_msec(), speed);
  if (status == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR) {
    gvf_dcf_pprz.unknown_thetas++;
  } else if (status == GVF_DCF_STATUS_PHASE_GATED) {
    gvf_dcf_pprz.gated_thetas++;
  }
}

/* ---------------------------------------------------------------- settings */

/* One float field of the configuration, at `offset`, set through the library (which refuses a value
 * out of range or one that breaks the confinement bound). */
static void set_config_float(size_t offset, float value, const char *what)
{
  struct gvf_dcf_config config;
  current_config(&config);
  memcpy((char *)&config + offset, &value, sizeof(value));
  apply_config(&config, what);
}

void gvf_dcf_pprz_SetK(float k)
{
  set_config_float(offsetof(struct gvf_dcf_config, gain_k), k, "setting k");
}

void gvf_dcf_pprz_SetRadius(float radius)
{
  if (flying_shape() == GVF_DCF_SHAPE_CIRCLE) {
    set_config_float(offsetof(struct gvf_dcf_config, radius_m), radius, "setting radius");
  } else if (radius >= 1.f && radius <= (float)GVF_DCF_MAX_RADIUS_M) {
    /* an ellipse flies: kept for the circle (the library checks it when the circle flies again) */
    circle_radius_m = radius;
    settings_from_config();
  } else {
    gvf_dcf_pprz.refused_settings++;
    report_refusal("setting radius", GVF_DCF_STATUS_INVALID_CONFIG);
    settings_from_config();
  }
}

void gvf_dcf_pprz_SetTimeout(float timeout)
{
  struct gvf_dcf_config config;
  current_config(&config);
  /* negative or NaN becomes a value the library refuses */
  config.timeout_ms = (timeout >= 0.f && timeout < 4.0e9f) ? (uint32_t)(timeout + 0.5f) : UINT32_MAX;
  apply_config(&config, "setting timeout");
}

void gvf_dcf_pprz_SetBroadtime(float broadtime)
{
  if (broadtime >= 0.f && broadtime <= (float)UINT16_MAX) {
    dcf_control.broadtime = (uint16_t)(broadtime + 0.5f);
  } else {
    gvf_dcf_pprz.refused_settings++;
    report_refusal("setting broadtime", GVF_DCF_STATUS_INVALID_CONFIG);
  }
}

void gvf_dcf_pprz_SetKe(float ke)
{
  set_config_float(offsetof(struct gvf_dcf_config, gain_ke), ke, "setting ke");
}

void gvf_dcf_pprz_SetKn(float kn)
{
  set_config_float(offsetof(struct gvf_dcf_config, gain_kn), kn, "setting kn");
}

void gvf_dcf_pprz_SetWindSource(float source)
{
  if (source > -0.5f && source < 2.5f) {
    dcf_control.wind_source = (uint8_t)(source + 0.5f);
    wind_started = false; /* hand the new source's wind over at the next tick */
  } else {
    gvf_dcf_pprz.refused_settings++;
    report_refusal("setting wind source", GVF_DCF_STATUS_INVALID_CONFIG);
  }
}

/* The link's latency and gate through the library (which refuses a latency above the timeout). */
static void apply_link(float latency, float gate, const char *what)
{
  uint32_t latency_ms = (latency >= 0.f && latency < 4.0e9f) ? (uint32_t)(latency + 0.5f) : UINT32_MAX;
  gvf_dcf_status status = gvf_dcf_set_link(&gvf_dcf_pprz_state, latency_ms, gate);
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_settings++;
    report_refusal(what, status);
  }
  settings_from_config();
}

void gvf_dcf_pprz_SetLatency(float latency)
{
  apply_link(latency, dcf_control.gate, "setting latency");
}

void gvf_dcf_pprz_SetGate(float gate)
{
  apply_link((float)dcf_control.latency, gate, "setting gate");
}

void gvf_dcf_pprz_SetS(float s)
{
  struct gvf_dcf_config config;
  current_config(&config);
  /* anything but +-1 (0, NaN) is handed over as 0, which the library refuses */
  config.direction = (s > 0.5f && s < 1.5f) ? 1 : ((s < -0.5f && s > -1.5f) ? -1 : 0);
  apply_config(&config, "setting s");
}
