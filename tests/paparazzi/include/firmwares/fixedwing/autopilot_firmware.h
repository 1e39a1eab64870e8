/*
 * Host stub of Paparazzi's firmwares/fixedwing/autopilot_firmware.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef AUTOPILOT_FIRMWARE_H
#define AUTOPILOT_FIRMWARE_H

#include "std.h"

#define LATERAL_MODE_MANUAL 0
#define LATERAL_MODE_ROLL_RATE 1
#define LATERAL_MODE_ROLL 2
#define LATERAL_MODE_COURSE 3

extern uint8_t lateral_mode;

#endif
