/*
 * Host stub of Paparazzi's generated/modules.h for the gvf_dcf glue tests: it includes the headers of
 * the modules a test program stands for, as the generated file includes those of the loaded modules.
 * The glue reads the GVF layout from them (written for these tests).
 *   STUB_GVF_COMMON=1  gvf_common is loaded; which gvf_common.h is found decides the layout (the
 *                      older one in include/, the one with the low-level control in include-gvf2025/,
 *                      put first on the include path)
 *   STUB_GVF_MODULE=1  a GVF module is loaded (gvf.h and its ellipse header; with STUB_GVF_LAYOUT_2025
 *                      the ellipse is declared in nav/nav_ellipse.h, as in gvf_classic)
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef GENERATED_MODULES_H
#define GENERATED_MODULES_H

#if defined(STUB_GVF_COMMON) && STUB_GVF_COMMON
#include "modules/guidance/gvf_common.h"
#endif

#if defined(STUB_GVF_MODULE) && STUB_GVF_MODULE
#include "modules/guidance/gvf/gvf.h"
#if defined(STUB_GVF_LAYOUT_2025)
#include "modules/guidance/gvf/nav/nav_ellipse.h"
#else
#include "modules/guidance/gvf/trajectories/gvf_ellipse.h"
#endif
#endif

#endif
