/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_telemetry.c
 *
 * The gvf_dcf module's periodic telemetry (see gvf_dcf_telemetry.h).
 */

#include "gvf_dcf_telemetry.h"
#include "gvf_dcf_pprz.h"

#include <string.h>

#include "generated/airframe.h"
#include "mcu_periph/sys_time.h"
#include "modules/datalink/downlink.h"

/* GVF telemetry is sent only this long after a flight-plan function of the module ran [ms] */
#define GVF_DCF_GVF_TELEMETRY_WINDOW_MS 200

/* GVF telemetry: trajectory kind of an ellipse (upstream GVF numbering) */
#define GVF_DCF_TRAJ_ELLIPSE 1

#define GVF_DCF_DECIDEG_PER_RAD (1800.f / 3.14159265358979f)

/* what the GVF telemetry shows: the last orbit any of the flight-plan functions flew */
static struct gvf_dcf_gvf_output gvf_last;
static float gvf_last_p[5];
/* whether a flight-plan function of the module has flown since init */
static bool gvf_flown;

void gvf_dcf_pprz_telemetry_reset(void)
{
  /* zero values and a valid struct_size (copies of library outputs keep it) */
  gvf_dcf_gvf_output_init(&gvf_last);
  memset(gvf_last_p, 0, sizeof(gvf_last_p));
  gvf_flown = false;
}

void gvf_dcf_pprz_telemetry_orbit(const struct gvf_dcf_gvf_output *out, float xc, float yc,
                                  float a, float b, float alpha)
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

  gvf_dcf_pprz_current_config(&config);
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
  gvf_dcf_pprz_current_config(&config);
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
#endif /* PERIODIC_TELEMETRY */

void gvf_dcf_pprz_telemetry_register(bool send_gvf_telemetry)
{
#if PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_DCF, send_dcf);
  if (send_gvf_telemetry) {
    register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_GVF, send_gvf);
  }
#else
  (void)send_gvf_telemetry;
#endif
}
