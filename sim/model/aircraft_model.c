/*
 * The aircraft model's functions with external linkage, for the simulator's Rust side
 * (sim/src/model.rs). The model itself is aircraft_model.h.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include "aircraft_model.h"

void dcf_model_start_extern(dcf_model_aircraft *ac, double east_m, double north_m, double heading_rad) {
  dcf_model_start(ac, east_m, north_m, heading_rad);
}

void dcf_model_advance_extern(dcf_model_aircraft *ac, const dcf_model_params *p, double roll_setpoint_rad) {
  dcf_model_advance(ac, p, roll_setpoint_rad);
}

double dcf_model_roll_alpha_extern(double roll_tau_s, double dt_s) { return dcf_model_roll_alpha(roll_tau_s, dt_s); }

void dcf_model_ground_velocity_extern(const dcf_model_aircraft *ac, const dcf_model_params *p, double *east_mps,
                                      double *north_mps) {
  dcf_model_ground_velocity(ac, p, east_mps, north_mps);
}

double dcf_model_heading_rad_extern(const dcf_model_aircraft *ac) { return dcf_model_heading_rad(ac); }
