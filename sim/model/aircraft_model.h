/*
 * The aircraft model: a fixed-wing aircraft at constant airspeed in a coordinated turn, its roll
 * lagging the roll set point, drifting with the wind. One source, used by the simulator (through
 * sim/build.rs and sim/src/model.rs), the examples, the C tests (tests/c/closed_loop.c), the firmware
 * closed loop under QEMU (tests/firmware/closed_loop.c) and the Paparazzi glue stub
 * (tests/paparazzi/pprz_stub.c).
 *
 * Frames and signs: ENU metres about the flight-plan origin; the heading is clockwise from north
 * (Paparazzi's course), kept as its sine and cosine and advanced by rotation (no trigonometry per
 * step but the roll's tangent); the roll is positive right wing down, and a right-wing-down roll turns
 * clockwise at the rate g tan(roll) / v.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef DCF_MODEL_AIRCRAFT_MODEL_H
#define DCF_MODEL_AIRCRAFT_MODEL_H

#include <math.h>

/* Paparazzi's gravity constant, the library's GVF_DCF_GRAVITY_MPS2 [m/s^2]. */
#define DCF_MODEL_GRAVITY_MPS2 9.806

/* The aircraft's true state. */
typedef struct dcf_model_aircraft {
  double east_m;      /* position east [m] */
  double north_m;     /* position north [m] */
  double sin_heading; /* sine of the heading (clockwise from north) */
  double cos_heading; /* cosine of the heading */
  double roll_rad;    /* roll, positive right wing down [rad] */
} dcf_model_aircraft;

/* What every aircraft of a flight shares. */
typedef struct dcf_model_params {
  double airspeed_mps;   /* constant airspeed [m/s] */
  double wind_east_mps;  /* wind towards the east [m/s] */
  double wind_north_mps; /* wind towards the north [m/s] */
  double roll_alpha;     /* share of the roll error closed per step: dcf_model_roll_alpha(tau, dt) */
  double roll_max_rad;   /* the roll never exceeds this [rad] */
  double dt_s;           /* integration step [s] */
} dcf_model_params;

/* The roll's first-order lag with time constant roll_tau_s, sampled every dt_s: 1 - exp(-dt / tau)
 * (1, no lag, for tau <= 0). */
static inline double dcf_model_roll_alpha(double roll_tau_s, double dt_s) {
  return roll_tau_s > 0.0 ? 1.0 - exp(-dt_s / roll_tau_s) : 1.0;
}

/* An aircraft at (east_m, north_m) with heading heading_rad (clockwise from north), wings level. */
static inline void dcf_model_start(dcf_model_aircraft *ac, double east_m, double north_m, double heading_rad) {
  ac->east_m = east_m;
  ac->north_m = north_m;
  ac->sin_heading = sin(heading_rad);
  ac->cos_heading = cos(heading_rad);
  ac->roll_rad = 0.0;
}

/* The heading, clockwise from north, in (-pi, pi] [rad]. */
static inline double dcf_model_heading_rad(const dcf_model_aircraft *ac) {
  return atan2(ac->sin_heading, ac->cos_heading);
}

/* The true ground velocity east and north [m/s]: airspeed along the heading plus the wind. */
static inline void dcf_model_ground_velocity(const dcf_model_aircraft *ac, const dcf_model_params *p,
                                             double *east_mps, double *north_mps) {
  *east_mps = p->airspeed_mps * ac->sin_heading + p->wind_east_mps;
  *north_mps = p->airspeed_mps * ac->cos_heading + p->wind_north_mps;
}

/* One step of dt_s towards the roll set point roll_setpoint_rad. */
static inline void dcf_model_advance(dcf_model_aircraft *ac, const dcf_model_params *p, double roll_setpoint_rad) {
  const double v = p->airspeed_mps, dt = p->dt_s;
  ac->roll_rad += (roll_setpoint_rad - ac->roll_rad) * p->roll_alpha;
  if (ac->roll_rad > p->roll_max_rad) {
    ac->roll_rad = p->roll_max_rad;
  } else if (ac->roll_rad < -p->roll_max_rad) {
    ac->roll_rad = -p->roll_max_rad;
  }
  const double rate = DCF_MODEL_GRAVITY_MPS2 * tan(ac->roll_rad) / v;
  /* Half a step of turn, as a rotation by a short series of its sine and cosine: the midpoint heading
   * moves the aircraft, a second half step gives the new heading. */
  const double half = 0.5 * rate * dt;
  const double h2 = half * half;
  const double sd = half * (1.0 - h2 / 6.0 * (1.0 - h2 / 20.0));
  const double cd = 1.0 - h2 / 2.0 * (1.0 - h2 / 12.0);
  const double sin_h = ac->sin_heading, cos_h = ac->cos_heading;
  const double sin_m = sin_h * cd + cos_h * sd, cos_m = cos_h * cd - sin_h * sd;
  ac->east_m += (v * sin_m + p->wind_east_mps) * dt;
  ac->north_m += (v * cos_m + p->wind_north_mps) * dt;
  const double sin_e = sin_m * cd + cos_m * sd, cos_e = cos_m * cd - sin_m * sd;
  /* One Newton step back to the unit circle keeps sin^2 + cos^2 = 1 over millions of steps. */
  const double renorm = 1.5 - 0.5 * (sin_e * sin_e + cos_e * cos_e);
  ac->sin_heading = sin_e * renorm;
  ac->cos_heading = cos_e * renorm;
}

#endif /* DCF_MODEL_AIRCRAFT_MODEL_H */
