/* Link-size image of everything the glue links: link_circle.c with the ellipse formation and the
 * standby orbits (link_calls.h). SPDX-License-Identifier: MIT OR Apache-2.0 */
#define LINK_GLUE 1
#include "link_circle.c"
