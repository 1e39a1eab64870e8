/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_datalink.h
 *
 * The gvf_dcf module's datalink, upstream's messages: DCF_REG_TABLE from the ground (neighbours and
 * desired angles, desired_sigma in tenths of a degree, nei_id 0 clears the table) and DCF_THETA
 * between the aircraft (an aircraft's phase, receiver = neighbour).
 */

#ifndef GVF_DCF_DATALINK_H
#define GVF_DCF_DATALINK_H

#include "std.h"

/** Datalink handlers (`<datalink>` of the module XML): `buf` points at the SENDER byte of the pprzlink
 *  v2 frame. */
extern void gvf_dcf_pprz_parse_reg_table(uint8_t *buf);
extern void gvf_dcf_pprz_parse_theta(uint8_t *buf);

/** Used by the module's files: sends our phase `theta` [rad] to every registered neighbour. */
extern void gvf_dcf_pprz_broadcast_theta(float theta, uint32_t now_ms);

#endif /* GVF_DCF_DATALINK_H */
