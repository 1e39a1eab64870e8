/*
 * Host stub of Paparazzi's modules/guidance/gvf/nav/nav_ellipse.h (gvf_classic's ellipse, since the
 * 2025 GVF refactor) for the gvf_dcf glue tests: the same gvf_ell_par as the older layout's
 * trajectories/gvf_ellipse.h declared, under the same include guard (written for these tests).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include "modules/guidance/gvf/trajectories/gvf_ellipse.h"
