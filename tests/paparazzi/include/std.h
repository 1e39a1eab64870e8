/*
 * Host stub of Paparazzi's std.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef STD_H
#define STD_H

#include <stdint.h>
#include <stdbool.h>

#ifndef TRUE
#define TRUE 1
#endif
#ifndef FALSE
#define FALSE 0
#endif

/* clamps _x in place to [_min, _max] / [-_max, _max] */
#define Bound(_x, _min, _max) { if ((_x) > (_max)) (_x) = (_max); else if ((_x) < (_min)) (_x) = (_min); }
#define BoundAbs(_x, _max) Bound(_x, -(_max), (_max))

#endif
