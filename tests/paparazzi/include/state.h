/*
 * Host stub of Paparazzi's state.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef STATE_H
#define STATE_H

#include "std.h"
#include "math/pprz_algebra_float.h"
#include "math/pprz_geodetic_float.h"

/* backing storage, owned by the simulated aircraft (tests/paparazzi/pprz_stub.c) */
extern struct EnuCoor_f stub_state_pos_enu;
extern struct EnuCoor_f stub_state_speed_enu;
extern struct FloatEulers stub_state_eulers;

/* as in Paparazzi, static inline: not link symbols */
static inline struct EnuCoor_f *stateGetPositionEnu_f(void)
{
  return &stub_state_pos_enu;
}

static inline struct EnuCoor_f *stateGetSpeedEnu_f(void)
{
  return &stub_state_speed_enu;
}

static inline struct FloatEulers *stateGetNedToBodyEulers_f(void)
{
  return &stub_state_eulers;
}

#endif
