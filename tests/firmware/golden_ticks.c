/* Golden ticks: a fixed, seeded sequence of configurations, neighbour messages and ticks run
 * through the C ABI, every output printed exactly. The same source is built for the host (linked
 * with the host release staticlib) and for the boards; scripts/firmware-test compares the two
 * outputs (bit for bit, else within 1e-5 relative or 1e-6 absolute).
 *
 * Output lines:  G <case> <tick> <field> <bits as 8 hex digits> <value %.9g>
 * (plus "G <case> <tick> receive<slot> <status> <status>" for the gated receptions of the wind cases)
 * Inputs are made from integers with one multiplication each (exact on every IEEE target, nothing
 * a compiler could contract into a fused multiply-add), so both builds see the same bits.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "gvf_dcf.h"

#define N_CASES 32
/* cases from here on fly the wind tick (gvf_dcf_set_wind, gvf_dcf_step_wind) with a link latency and
 * the phase gate (gvf_dcf_receive_phase_gated); the first ones are unchanged */
#define FIRST_WIND_CASE 24
#define N_TICKS 40

static uint32_t rng;
static uint32_t next(void)
{
    rng = rng * 1664525u + 1013904223u;
    return rng >> 8; /* 24 bits */
}
/* A uniform integer in [lo, hi], times scale. */
static float uniform(int32_t lo, int32_t hi, float scale)
{
    int32_t v = lo + (int32_t)(next() % (uint32_t)(hi - lo + 1));
    return (float)v * scale;
}

static unsigned failures;

/* A wind of up to 8 m/s per component at 5 to 20 m/s of airspeed (beyond the bound at times: scaled). */
static void set_random_wind(gvf_dcf_state *state, int c)
{
    gvf_dcf_wind wind;
    gvf_dcf_wind_init(&wind);
    wind.east_mps = uniform(-800, 800, 0.01f);
    wind.north_mps = uniform(-800, 800, 0.01f);
    wind.airspeed_mps = uniform(500, 2000, 0.01f);
    gvf_dcf_status st = gvf_dcf_set_wind(state, &wind);
    if (st != GVF_DCF_STATUS_OK) {
        printf("FAIL case %d: set_wind: %s\n", c, gvf_dcf_status_name(st));
        failures++;
    }
}

static void put_f(int c, int t, const char *field, float v)
{
    uint32_t bits;
    memcpy(&bits, &v, sizeof bits);
    printf("G %d %d %s %08lx %.9g\n", c, t, field, (unsigned long)bits, (double)v);
}
static void put_u(int c, int t, const char *field, uint32_t v)
{
    printf("G %d %d %s %08lx %lu\n", c, t, field, (unsigned long)v, (unsigned long)v);
}

int main(void)
{
    char name[32];
    for (int c = 0; c < N_CASES; c++) {
        rng = 0x9E3779B9u * (uint32_t)(c + 1);
        gvf_dcf_config config;
        gvf_dcf_config_default(&config);
        config.radius_m = uniform(40, 400, 1.0f);
        config.direction = (next() & 1u) ? 1 : -1;
        config.predict_phase = (uint32_t)(c % 3 != 0);
        config.max_neighbors = GVF_DCF_MAX_NEIGHBORS;
        int neighbors = c % 9; /* 0..8 */
        /* largest k with r - pi k N >= 1 m, then a random fraction of it */
        float k_max = neighbors ? (config.radius_m - 2.0f) / (3.2f * (float)neighbors) : 20.0f;
        config.gain_k = k_max * uniform(1, 100, 0.01f);
        config.gain_ke = uniform(1, 300, 0.01f);
        config.gain_kn = uniform(1, 300, 0.01f);
        gvf_dcf_state state;
        if (gvf_dcf_init(&state, 1, &config) != GVF_DCF_STATUS_OK) {
            printf("FAIL case %d: init\n", c);
            failures++;
            continue;
        }
        for (int j = 0; j < neighbors; j++) {
            gvf_dcf_status st = gvf_dcf_register_neighbor(&state, (uint8_t)(2 + j), uniform(-3141, 3141, 0.001f));
            if (st != GVF_DCF_STATUS_OK) {
                printf("FAIL case %d: register %d: %s\n", c, j, gvf_dcf_status_name(st));
                failures++;
            }
        }
        int windy = c >= FIRST_WIND_CASE;
        if (windy) {
            gvf_dcf_status st = gvf_dcf_set_wind_bound(&state, uniform(10, 80, 0.01f));
            uint32_t latency_ms = next() % 300u;
            float gate_rad = uniform(0, 500, 0.001f);
            if (st == GVF_DCF_STATUS_OK) {
                st = gvf_dcf_set_link(&state, latency_ms, gate_rad);
            }
            if (st != GVF_DCF_STATUS_OK) {
                printf("FAIL case %d: wind bound or link: %s\n", c, gvf_dcf_status_name(st));
                failures++;
            }
            set_random_wind(&state, c);
        }
        int32_t cx_cm = 100 * (int32_t)uniform(-500, 500, 1.0f), cy_cm = 100 * (int32_t)uniform(-500, 500, 1.0f);
        float cx = (float)cx_cm * 0.01f, cy = (float)cy_cm * 0.01f;
        uint32_t now_ms = 4294960000u + next() % 10000u; /* wraps during some cases */
        for (int t = 0; t < N_TICKS; t++) {
            now_ms += 50u;
            for (int j = 0; j < neighbors; j++) {
                if (next() % 4u == 0u) {
                    /* one draw per statement: argument evaluation order is unspecified in C */
                    float theta = uniform(-3141, 3141, 0.001f);
                    uint32_t sent_ms = now_ms - next() % 2000u;
                    if (windy) {
                        float speed = uniform(0, 2000, 0.01f);
                        gvf_dcf_status st = gvf_dcf_receive_phase_gated(&state, (uint8_t)(2 + j), theta, sent_ms, speed);
                        printf("G %d %d receive%d %08x %d\n", c, t, j, (unsigned)st, (int)st);
                    } else {
                        gvf_dcf_receive_phase(&state, (uint8_t)(2 + j), theta, sent_ms);
                    }
                }
            }
            if (windy && t % 10 == 9) {
                set_random_wind(&state, c);
            }
            gvf_dcf_tick_input in;
            gvf_dcf_tick_input_init(&in);
            in.vehicle.position_east_m = (float)(cx_cm + (int32_t)uniform(-60000, 60000, 1.0f)) * 0.01f;
            in.vehicle.position_north_m = (float)(cy_cm + (int32_t)uniform(-60000, 60000, 1.0f)) * 0.01f;
            in.vehicle.velocity_east_mps = uniform(-2000, 2000, 0.01f);
            in.vehicle.velocity_north_mps = uniform(-2000, 2000, 0.01f);
            in.vehicle.pitch_rad = uniform(-300, 300, 0.001f);
            in.center_east_m = cx;
            in.center_north_m = cy;
            in.now_ms = now_ms;
            gvf_dcf_tick_output out;
            gvf_dcf_tick_output_init(&out);
            gvf_dcf_status st = windy ? gvf_dcf_step_wind(&state, &in, &out) : gvf_dcf_step(&state, &in, &out);
            put_u(c, t, "status", (uint32_t)st);
            put_f(c, t, "roll", out.gvf.roll_setpoint_rad);
            put_f(c, t, "error", out.gvf.error);
            put_f(c, t, "omega", out.gvf.omega_rad_s);
            put_f(c, t, "omega_d", out.gvf.omega_d_rad_s);
            put_f(c, t, "heading_error", out.gvf.heading_error);
            put_f(c, t, "n_norm", out.gvf.n_norm);
            put_f(c, t, "t_norm", out.gvf.t_norm);
            put_f(c, t, "radius_command", out.radius_command_m);
            put_f(c, t, "u", out.formation_u_m);
            put_f(c, t, "theta", out.theta_rad);
            for (int j = 0; j < GVF_DCF_MAX_NEIGHBORS; j++) {
                snprintf(name, sizeof name, "e%d", j);
                put_f(c, t, name, out.neighbor_error_rad[j]);
            }
            put_u(c, t, "fresh_mask", out.neighbor_fresh_mask);
            put_u(c, t, "counts", (uint32_t)out.fresh_count | ((uint32_t)out.neighbor_count << 8));
        }
    }
    printf("golden_ticks: %d cases x %d ticks, %u failures\n", N_CASES, N_TICKS, failures);
    return failures == 0 ? 0 : 1;
}
