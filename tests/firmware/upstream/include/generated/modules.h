/* Stub of Paparazzi's generated/modules.h for scripts/upstream-bench: the headers of the modules a
 * DCF aircraft loads, in the 2024 layout (gvf_module: gvf.h declares the ellipse) or the 2025 one
 * (gvf_classic: nav/nav_ellipse.h), whichever the tree has.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef MODULES_H
#define MODULES_H

#include "autopilot.h"
#include "state.h"
#include "modules/guidance/gvf/gvf.h"
#if __has_include("modules/guidance/gvf/nav/nav_ellipse.h")
#include "modules/guidance/gvf/nav/nav_ellipse.h"
#endif
#include "modules/multi/dcf/dcf.h"

#endif
