/* The harness's side of the Paparazzi stubs in include/ (stubs.c defines them).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef UPSTREAM_STUBS_H
#define UPSTREAM_STUBS_H

#include <stdint.h>

#include "std.h"
#include "state.h"
#include "autopilot.h"
#include "mcu_periph/sys_time.h"
#include "modules/nav/common_nav.h"
#include "modules/datalink/telemetry.h"
#include "firmwares/fixedwing/nav.h"
#include "firmwares/fixedwing/stabilization/stabilization_attitude.h"
#include "firmwares/fixedwing/guidance/guidance_v_n.h"

#define STUB_N_WAYPOINTS 4

extern uint32_t stub_time_ms;             /* what get_sys_time_msec returns [ms] */
extern uint8_t stub_ap_mode;              /* what autopilot_get_mode returns */
extern unsigned stub_theta_sends;         /* DCF_THETA messages sent */
extern unsigned stub_state_conversions;   /* state reads of a value the harness did not set */
extern uint8_t stub_last_theta_receiver;  /* receiver of the last DCF_THETA */

#endif
