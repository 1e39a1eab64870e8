/*
 * Host stub of Paparazzi's modules/guidance/gvf/gvf.h (the GVF module) for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's types (written for these tests).
 *
 * Included (through generated/modules.h) only in the "GVF module loaded" variants, which link
 * tests/paparazzi/gvf_module_stub.c, the definition of gvf_control.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef GVF_H
#define GVF_H

#include "std.h"

/* the GVF module's controller state: gains, last error, direction s (+1 / -1) */
typedef struct {
  float ke;
  float kn;
  float error;
  float omega;
  float speed;
  int8_t s;
  bool align;
} gvf_con;

extern gvf_con gvf_control;

#endif
