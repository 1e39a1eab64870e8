/*
 * Host stub of Paparazzi's modules/guidance/gvf/trajectories/gvf_ellipse.h (the GVF module's ellipse)
 * for the gvf_dcf glue tests. Declares only what the glue uses, with Paparazzi's types (written for
 * these tests). See ../gvf.h for how the definitions are provided or left out.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef GVF_ELLIPSE_H
#define GVF_ELLIPSE_H

#include "modules/guidance/gvf/gvf.h"

/* the ellipse trajectory's GCS parameters: gains, semi-axes [m], rotation [deg] */
typedef struct {
  float ke;
  float kn;
  float a;
  float b;
  float alpha;
} gvf_ell_par;

extern gvf_ell_par gvf_ellipse_par;

#endif
