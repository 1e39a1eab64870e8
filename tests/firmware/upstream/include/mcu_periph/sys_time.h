/* Stub of Paparazzi's mcu_periph/sys_time.h for scripts/upstream-bench: the time is the harness's
 * (out of line as in Paparazzi; ChibiOS's takes a mutex and reads the counter, this one returns a
 * variable).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef SYS_TIME_H
#define SYS_TIME_H

#include <stdint.h>

extern uint32_t get_sys_time_msec(void);

#endif
