/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_control.h
 *
 * The aircraft side of a gvf_dcf tick: the state estimate handed to the library, and the command it
 * returns flown, for a fixed-wing aircraft or a rover in either GVF layout of Paparazzi. Used by the
 * module's files only.
 */

#ifndef GVF_DCF_CONTROL_H
#define GVF_DCF_CONTROL_H

#include "std.h"
#include "gvf_dcf.h"

/** The state estimate as the library takes it (position, ground velocity or a rover's heading,
 *  pitch). */
extern void gvf_dcf_pprz_read_vehicle(struct gvf_dcf_vehicle *vehicle);

/** Flies the tracker's command in AUTO2 and keeps gvf_common's command and information current in
 *  every mode (as the GVF module's trajectories do). `kappa` is the curvature of the orbit flown, as
 *  gvf_common holds it [1/m]. Returns whether the autopilot is in AUTO2. */
extern bool gvf_dcf_pprz_fly(const struct gvf_dcf_gvf_output *gvf, float kappa);

#endif /* GVF_DCF_CONTROL_H */
