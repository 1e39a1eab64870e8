/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_telemetry.h
 *
 * The gvf_dcf module's periodic telemetry: DCF (the neighbour table and the errors, as upstream) and
 * GVF (the orbit flown, as the GVF module sends it for its own trajectories). Used by the module's
 * files only.
 */

#ifndef GVF_DCF_TELEMETRY_H
#define GVF_DCF_TELEMETRY_H

#include "std.h"
#include "gvf_dcf.h"

/** Module init: no orbit flown yet (the GVF telemetry stays silent). */
extern void gvf_dcf_pprz_telemetry_reset(void);

/** Registers the DCF telemetry and, if `send_gvf`, the GVF one (DCF_SEND_GVF_TELEMETRY); nothing
 *  without PERIODIC_TELEMETRY. */
extern void gvf_dcf_pprz_telemetry_register(bool send_gvf);

/** What the GVF telemetry shows: the orbit a flight-plan function of the module flew last, with the
 *  tracker's output `out`: centre (`xc`, `yc`) [m], semi-axes `a`, `b` [m], clockwise rotation
 *  `alpha` [rad] (a circle: a = b, alpha = 0). Also notes when (gvf_dcf_pprz.last_flown_ms). */
extern void gvf_dcf_pprz_telemetry_orbit(const struct gvf_dcf_gvf_output *out, float xc, float yc,
                                         float a, float b, float alpha);

#endif /* GVF_DCF_TELEMETRY_H */
