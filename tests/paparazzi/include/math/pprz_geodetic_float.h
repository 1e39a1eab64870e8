/*
 * Host stub of Paparazzi's math/pprz_geodetic_float.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZ_GEODETIC_FLOAT_H
#define PPRZ_GEODETIC_FLOAT_H

struct EnuCoor_f {
  float x;
  float y;
  float z;
};

#endif
