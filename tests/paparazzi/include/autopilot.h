/*
 * Host stub of Paparazzi's autopilot.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef AUTOPILOT_H
#define AUTOPILOT_H

#include "std.h"

#define AP_MODE_MANUAL 0
#define AP_MODE_AUTO1 1
#define AP_MODE_AUTO2 2

extern uint8_t autopilot_get_mode(void);

#endif
