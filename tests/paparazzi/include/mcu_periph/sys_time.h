/*
 * Host stub of Paparazzi's mcu_periph/sys_time.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef SYS_TIME_H
#define SYS_TIME_H

#include <stdint.h>

extern uint32_t get_sys_time_msec(void);

#endif
