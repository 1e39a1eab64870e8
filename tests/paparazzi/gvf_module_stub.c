/*
 * Stands for Paparazzi's GVF module (gvf_module) in the gvf_dcf glue tests: the strong definitions
 * of the two globals the glue follows when that module is loaded. Linked only into the "GVF module
 * loaded" variants; without it the test's weak declarations stay undefined (address NULL) and the
 * glue, built without the GVF module's headers, references neither.
 * Values as the GVF module leaves them after its init (gains 1, clockwise, 80 m circle).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include "modules/guidance/gvf/trajectories/gvf_ellipse.h"

gvf_con gvf_control = {1.f, 1.f, 0.f, 0.f, 0.f, 1, false};
gvf_ell_par gvf_ellipse_par = {1.f, 1.f, 80.f, 80.f, 0.f};
