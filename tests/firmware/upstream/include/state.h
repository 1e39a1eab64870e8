/* Stub of Paparazzi's state.h for scripts/upstream-bench. As in Paparazzi, each getter is static
 * inline and returns a cached value behind a test of its status bit (Paparazzi converts on the first
 * read after an update; the harness sets every value and its bit before a measured call, so the
 * conversion is never taken, as on the second read of a tick in flight).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef STATE_H
#define STATE_H

#include <stdint.h>

#include "math/pprz_algebra_float.h"
#include "math/pprz_geodetic_float.h"

#define STUB_POS_ENU_F 1u
#define STUB_SPEED_HNORM_F 2u
#define STUB_SPEED_HDIR_F 4u
#define STUB_SPEED_ENU_F 8u
#define STUB_EULERS_F 16u

struct stub_state {
  uint32_t status;         /* STUB_* bits: which values are valid */
  struct EnuCoor_f pos;    /* [m] */
  struct EnuCoor_f speed;  /* [m/s] */
  float h_speed_norm;      /* [m/s] */
  float h_speed_dir;       /* course, from north, clockwise [rad] */
  struct FloatEulers eulers;
};
extern struct stub_state stub_state;

/* never taken in the benchmark (every bit set); out of line as Paparazzi's conversions are */
extern void stub_state_convert(uint32_t bit);

static inline struct EnuCoor_f *stateGetPositionEnu_f(void)
{
  if (!(stub_state.status & STUB_POS_ENU_F)) stub_state_convert(STUB_POS_ENU_F);
  return &stub_state.pos;
}

static inline struct EnuCoor_f *stateGetSpeedEnu_f(void)
{
  if (!(stub_state.status & STUB_SPEED_ENU_F)) stub_state_convert(STUB_SPEED_ENU_F);
  return &stub_state.speed;
}

static inline float stateGetHorizontalSpeedNorm_f(void)
{
  if (!(stub_state.status & STUB_SPEED_HNORM_F)) stub_state_convert(STUB_SPEED_HNORM_F);
  return stub_state.h_speed_norm;
}

static inline float stateGetHorizontalSpeedDir_f(void)
{
  if (!(stub_state.status & STUB_SPEED_HDIR_F)) stub_state_convert(STUB_SPEED_HDIR_F);
  return stub_state.h_speed_dir;
}

static inline struct FloatEulers *stateGetNedToBodyEulers_f(void)
{
  if (!(stub_state.status & STUB_EULERS_F)) stub_state_convert(STUB_EULERS_F);
  return &stub_state.eulers;
}

#endif
