/*
 * Host stub of Paparazzi's modules/guidance/gvf_common.h as it was before the 2025 GVF refactor (the
 * layout with gvf_module): the command and information every GVF module writes, no low-level
 * control. Declares only what the glue uses, with Paparazzi's types (written for these tests).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef GVF_COMMON_H
#define GVF_COMMON_H

#include "std.h"

/* the turn-rate command a rover's steering reads [rad/s] */
typedef struct {
  float omega;
} gvf_common_omega;

extern gvf_common_omega gvf_c_omega;

/* curvature [1/m] and orientation error of the trajectory flown, and their rates */
typedef struct {
  float kappa;
  float kappa_dot;
  float ori_err;
  float ori_err_dot;
} gvf_common_params;

extern gvf_common_params gvf_c_info;

#endif
