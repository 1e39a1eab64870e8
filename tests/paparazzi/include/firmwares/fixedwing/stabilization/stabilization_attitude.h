/*
 * Host stub of Paparazzi's firmwares/fixedwing/stabilization/stabilization_attitude.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef STABILIZATION_ATTITUDE_FW_H
#define STABILIZATION_ATTITUDE_FW_H

extern float h_ctl_roll_setpoint;
extern float h_ctl_roll_max_setpoint;

#endif
