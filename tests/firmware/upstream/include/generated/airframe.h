/* Stub of Paparazzi's generated/airframe.h for scripts/upstream-bench: no airframe define, so that
 * upstream's files take their own defaults.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef AIRFRAME_H
#define AIRFRAME_H

#ifndef AC_ID
#define AC_ID 1
#endif

#endif
