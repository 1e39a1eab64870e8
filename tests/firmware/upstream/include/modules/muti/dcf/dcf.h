/* The 2024 tree's dcf.c includes "modules/muti/dcf/dcf.h" (sic): this stub forwards to the tree's
 * own modules/multi/dcf/dcf.h.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include "modules/multi/dcf/dcf.h"
