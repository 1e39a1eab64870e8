/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_wind.h
 *
 * The gvf_dcf module's wind source: what the circle formation knows of the wind
 * (dcf_control.wind_source, airframe define DCF_WIND_SOURCE): 0 none (gvf_dcf_step, upstream's law),
 * 1 Paparazzi's state (stateGetHorizontalWindspeed_f and stateGetAirspeed_f: a wind estimator or
 * air-data module must fill them), 2 the library's on-board estimate from the ground velocity.
 * Used by the module's files only.
 */

#ifndef GVF_DCF_WIND_H
#define GVF_DCF_WIND_H

#include "std.h"
#include "gvf_dcf.h"

/** Module init: the on-board estimate with time constant `tau_s` [s] (refused: the library's
 *  default, reported), nothing handed over yet. */
extern void gvf_dcf_pprz_wind_reset(float tau_s);

/** Hands the chosen source's wind over at the next tick (after the source changed). */
extern void gvf_dcf_pprz_wind_restart(void);

/** Makes the library forget the wind (the gate predicts at the plain tick's rate again) and hands the
 *  wind over at the next wind tick. Ellipses are flown without the wind. */
extern void gvf_dcf_pprz_wind_forget(void);

/** Feeds the on-board estimate with the ground velocity of `vehicle` every formation tick, and hands
 *  the wind of dcf_control.wind_source to the library once a second. Returns whether the wind tick
 *  flies (a wind source is chosen and the library accounts for its wind): without a wind the plain
 *  tick flies. */
extern bool gvf_dcf_pprz_wind_follow(const struct gvf_dcf_vehicle *vehicle, uint32_t now_ms);

#endif /* GVF_DCF_WIND_H */
