/* Link-size image of a circle formation: every library function the glue calls for
 * distributed_circular, its datalink, settings, telemetry and init (link_calls.h), referenced and
 * nothing else; scripts/firmware-test reads the Rust .text of this image from its link map.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "fw.h"
#include "gvf_dcf.h"
#include "link_calls.h"

#define ADDRESS(f) (uintptr_t)&f,
static volatile uintptr_t used[] = {GVF_DCF_CIRCLE_FORMATION_CALLS(ADDRESS)
#ifdef LINK_GLUE
                                        GVF_DCF_ELLIPSE_AND_STANDBY_CALLS(ADDRESS)
#endif
                                    /* A Paparazzi firmware links newlib's memcpy and sqrtf for its own code
                                     * (scripts/paparazzi-check reads it in the maps): so does this image,
                                     * so that the library's weak copies are not counted as the glue's. */
                                    (uintptr_t)&memcpy, (uintptr_t)&sqrtf};

int main(void)
{
    unsigned n = 0;
    for (unsigned i = 0; i < sizeof used / sizeof used[0]; i++) {
        FW_CHECK(used[i] != 0, "function linked");
        n++;
    }
    fw_result("linked_functions", (long long)n);
#ifdef LINK_GLUE
    return fw_test_summary("link_glue");
#else
    return fw_test_summary("link_circle");
#endif
}
