/*
 * Host stub of Paparazzi's modules/guidance/gvf_common.h since the 2025 GVF refactor (gvf_classic):
 * the low-level control every GVF module flies through, the nav-mode macro and the common command,
 * information and gains, for fixed-wing aircraft and (with ROVER_FIRMWARE) rovers. Declares only what the glue uses, with Paparazzi's types
 * (written for these tests; tests/paparazzi/gvf_common_stub.c defines them).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef GVF_COMMON_H
#define GVF_COMMON_H

#include "std.h"

#if defined(ROVER_FIRMWARE)
#include "firmwares/rover/navigation.h"
#define gvf_setNavMode(_navMode) (nav.mode = _navMode)
#define GVF_MODE_CIRCLE NAV_MODE_CIRCLE
#else
extern uint8_t horizontal_mode;
#define HORIZONTAL_MODE_CIRCLE 2
#define gvf_setNavMode(_navMode) (horizontal_mode = _navMode)
#define GVF_MODE_CIRCLE HORIZONTAL_MODE_CIRCLE
#endif

#define GVF_GRAVITY 9.806

typedef struct {
  float omega;
} gvf_common_ctrl;

typedef struct {
  float kappa;
  float ori_err;
} gvf_common_info;

typedef struct {
  float k_roll;
  float k_climb;
} gvf_common_params;

extern gvf_common_ctrl gvf_c_ctrl;
extern gvf_common_info gvf_c_info;
extern gvf_common_params gvf_c_params;

extern void gvf_low_level_control_2D(float omega);

#endif
