/*
 * Host stub of Paparazzi's state.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef STATE_H
#define STATE_H

#include <math.h>

#include "std.h"
#include "math/pprz_algebra_float.h"
#include "math/pprz_geodetic_float.h"

/* backing storage, owned by the simulated aircraft (tests/paparazzi/pprz_stub.c) */
extern struct EnuCoor_f stub_state_pos_enu;
extern struct EnuCoor_f stub_state_speed_enu;
extern struct FloatEulers stub_state_eulers;
/* the wind as Paparazzi's state holds it: x north, y east */
extern struct FloatVect2 stub_state_wind_ne;
extern float stub_state_airspeed;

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

static inline struct FloatVect2 *stateGetHorizontalWindspeed_f(void)
{
  return &stub_state_wind_ne;
}

static inline float stateGetAirspeed_f(void)
{
  return stub_state_airspeed;
}

static inline float stateGetHorizontalSpeedNorm_f(void)
{
  return sqrtf(stub_state_speed_enu.x * stub_state_speed_enu.x + stub_state_speed_enu.y * stub_state_speed_enu.y);
}

#endif
