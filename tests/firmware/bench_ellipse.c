/* Firmware benchmark of the ellipse formation tick (gvf_dcf_step_ellipse): bench_step.c on a
 * 160 m x 80 m ellipse turned 0.5 rad, same figures and keys, its own budget (<= 450 instructions
 * with no neighbour, <= 40 per extra neighbour). SPDX-License-Identifier: MIT OR Apache-2.0 */
#define BENCH_ELLIPSE 1
#include "bench_step.c"
