/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_settings.h
 *
 * The gvf_dcf module's GCS settings (`dcf_control`, declared in gvf_dcf_pprz.h): one handler per
 * setting, each handing its own field of the configuration to the library, which refuses a value out
 * of range or one that breaks the confinement bound (then the setting keeps the previous value).
 */

#ifndef GVF_DCF_SETTINGS_H
#define GVF_DCF_SETTINGS_H

#include "std.h"
#include "gvf_dcf.h"

/** GCS settings handlers (`header="gvf_dcf/gvf_dcf_pprz" handler="SetX"` in the module XML). */
extern void gvf_dcf_pprz_SetK(float k);
extern void gvf_dcf_pprz_SetRadius(float radius);
extern void gvf_dcf_pprz_SetTimeout(float timeout);
extern void gvf_dcf_pprz_SetBroadtime(float broadtime);
extern void gvf_dcf_pprz_SetKe(float ke);
extern void gvf_dcf_pprz_SetKn(float kn);
extern void gvf_dcf_pprz_SetS(float s);
extern void gvf_dcf_pprz_SetWindSource(float source);
extern void gvf_dcf_pprz_SetLatency(float latency);
extern void gvf_dcf_pprz_SetGate(float gate);

/* Used by the module's files. */

/** Makes the GCS-visible settings mirror the library's configuration (after any change of it). */
extern void gvf_dcf_pprz_settings_from_config(void);

/** Initialises `config` (struct_size included) and fills it with the library's current configuration,
 *  or leaves the defaults if the library refuses (a refused get_config writes nothing). */
extern void gvf_dcf_pprz_current_config(struct gvf_dcf_config *config);

/** The radius of the formation circle [m]: dcf_control.radius, kept while an ellipse flies (whose size
 *  is the flight plan's), applied when distributed_circular() flies again. */
extern float gvf_dcf_pprz_circle_radius(void);

/** With the GVF module loaded, fly its direction and ellipse gains (nothing otherwise). A set the
 *  library refuses is reported once (not every tick) and the previous configuration stays. */
extern void gvf_dcf_pprz_follow_gvf_module(void);

#endif /* GVF_DCF_SETTINGS_H */
