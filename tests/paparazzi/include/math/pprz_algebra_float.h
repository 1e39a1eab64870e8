/*
 * Host stub of Paparazzi's math/pprz_algebra_float.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZ_ALGEBRA_FLOAT_H
#define PPRZ_ALGEBRA_FLOAT_H

struct FloatVect2 {
  float x;
  float y;
};

struct FloatEulers {
  float phi;
  float theta;
  float psi;
};

#endif
