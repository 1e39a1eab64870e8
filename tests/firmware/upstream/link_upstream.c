/* What a firmware links for upstream's DCF module, for its code size (scripts/upstream-bench reads
 * this image's link map): the module's init functions, its per-tick call and its two datalink
 * handlers, with the stubs; no harness, so that the newlib math counted is upstream's alone.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include "stubs.h"
#include "modules/multi/dcf/dcf.h"
#include "modules/guidance/gvf/gvf.h"

int main(void)
{
    struct stub_dl_msg msg = {.sender_id = 2, .ac_id = AC_ID, .nei_id = 2, .desired_sigma = 0, .theta = 0.5f};
    gvf_init();
    dcf_init();
    parseRegTable((uint8_t *)&msg);
    parseThetaTable((uint8_t *)&msg);
    waypoints[1] = (struct point){12.0f, -7.0f, 50.0f};
    stub_state.status = STUB_POS_ENU_F | STUB_SPEED_HNORM_F | STUB_SPEED_HDIR_F | STUB_SPEED_ENU_F | STUB_EULERS_F;
    stub_state.h_speed_norm = 13.0f;
    return distributed_circular(1) ? 0 : 1;
}
