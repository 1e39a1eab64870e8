/* Firmware benchmark of the wind-aware circle tick (gvf_dcf_step_wind): bench_step.c with 5 m/s of
 * wind towards the east-north-east (4.7 m/s east, 1.7 m/s north) at 13 m/s (gvf_dcf_set_wind, the
 * bound 0.5), and what gvf_dcf_set_wind costs once (set_wind_insn). Same figures and keys,
 * its own budget: at most 60 instructions more than the circle tick's (<= 410 with no neighbour,
 * <= 560 with four, <= 40 per extra neighbour). SPDX-License-Identifier: MIT OR Apache-2.0 */
#define BENCH_WIND 1
#include "bench_step.c"
