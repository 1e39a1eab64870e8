/*
 * Host stub of Paparazzi's generated/airframe.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef AIRFRAME_H
#define AIRFRAME_H

/* the tests pass AC_ID and the DCF_* defines with -D */
#ifndef AC_ID
#define AC_ID 1
#endif

#endif
