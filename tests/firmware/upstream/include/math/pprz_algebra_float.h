/* Stub of Paparazzi's math/pprz_algebra_float.h for scripts/upstream-bench: the one type upstream's
 * DCF and GVF files use, with Paparazzi's field names.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef PPRZ_ALGEBRA_FLOAT_H
#define PPRZ_ALGEBRA_FLOAT_H

struct FloatEulers {
  float phi;   /* roll [rad] */
  float theta; /* pitch [rad] */
  float psi;   /* yaw [rad] */
};

#endif
