/* Host driver for scripts/host-bench: CALLS calls of gvf_dcf_step with N fresh neighbours
 * (r = 80 m, k = 2, the firmware benchmark's setup), for valgrind --tool=callgrind.
 * Usage: callgrind_step N CALLS
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gvf_dcf.h"

int main(int argc, char **argv)
{
    int neighbors = argc > 1 ? atoi(argv[1]) : 0;
    long calls = argc > 2 ? atol(argv[2]) : 1000;
    const uint32_t now_ms = 123456u;
    gvf_dcf_config config;
    gvf_dcf_state state;
    gvf_dcf_config_default(&config);
    config.gain_k = 2.0f;
    config.max_neighbors = GVF_DCF_MAX_NEIGHBORS;
    if (gvf_dcf_init(&state, 1, &config) != GVF_DCF_STATUS_OK) return 1;
    for (int j = 0; j < neighbors; j++) {
        if (gvf_dcf_register_neighbor(&state, (uint8_t)(2 + j), 0.3f * (float)(j - 3)) != GVF_DCF_STATUS_OK ||
            gvf_dcf_receive_phase(&state, (uint8_t)(2 + j), -2.9f + 0.7f * (float)j,
                                  now_ms - 100u - 37u * (uint32_t)j) != GVF_DCF_STATUS_OK)
            return 1;
    }
    gvf_dcf_tick_input in;
    gvf_dcf_tick_output out;
    if (gvf_dcf_tick_input_init(&in) != GVF_DCF_STATUS_OK || gvf_dcf_tick_output_init(&out) != GVF_DCF_STATUS_OK)
        return 1;
    in.vehicle.position_east_m = 97.0f;
    in.vehicle.position_north_m = -7.0f;
    in.vehicle.velocity_east_mps = 0.5f;
    in.vehicle.velocity_north_mps = -13.0f;
    in.vehicle.pitch_rad = 0.05f;
    in.center_east_m = 12.0f;
    in.center_north_m = -7.0f;
    in.now_ms = now_ms;
    unsigned fresh = 0;
    for (long i = 0; i < calls; i++) {
        if (gvf_dcf_step(&state, &in, &out) != GVF_DCF_STATUS_OK) return 1;
        fresh += out.fresh_count;
    }
    return fresh == (unsigned)(neighbors * calls) ? 0 : 1;
}
