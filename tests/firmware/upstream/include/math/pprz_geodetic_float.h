/* Stub of Paparazzi's math/pprz_geodetic_float.h for scripts/upstream-bench.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef PPRZ_GEODETIC_FLOAT_H
#define PPRZ_GEODETIC_FLOAT_H

struct EnuCoor_f {
  float x; /* east [m] */
  float y; /* north [m] */
  float z; /* up [m] */
};

#endif
