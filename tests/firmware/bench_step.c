/* Firmware benchmark of the per-tick call through the C ABI (gvf_dcf_step):
 *   - instructions per call (QEMU -icount shift=10 + SysTick, calibrated against 1000 nops; a
 *     count includes the call's `bl`) with 0, 1, 2, 4 and 8 fresh neighbours;
 *   - stack bytes used by one call (painted stack, deepest overwritten word).
 * Every configuration uses r = 80 m, k = 2 m/rad, so that 8 neighbours still satisfy the
 * confinement condition r - pi k N >= 1 m (80 - 16 pi = 29.7 m); k = 10 (the default) takes two.
 * Each count is the largest over 16 positions around the circle (the branches of atan2 and of
 * the wraps depend on the data); the first position's count is printed too.
 * RESULT keys: step_insn_N (max), step_insn_N_first, step_stack_bytes.
 * On mps2-an386 the budget is reported (BUDGET ok/over lines, RESULT budget_over N): the
 *   instructions with no neighbour, with four and per extra neighbour of this float ABI's
 *   BUDGET_* below, and the stack; built with -DBENCH_ENFORCE_BUDGET (scripts/firmware-test
 *   --budget) the guest fails when one is exceeded. The targets (TARGET_* below) are reported
 *   beside them (TARGET met/missed lines, RESULT target_missed N).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include <stdint.h>
#include <string.h>

#include "fw.h"
#include "gvf_dcf.h"

#define N_POSITIONS 16

/* The per-tick targets, the same for every tick and both float ABIs: at most TARGET_INSN_0
 * instructions with no neighbour and TARGET_INSN_PER_NEIGHBOR per fresh neighbour, less than
 * TARGET_STACK_BYTES of stack, each met only with TARGET_HEADROOM_PERCENT to spare (TARGET met /
 * missed lines, RESULT target_missed N). */
#define TARGET_INSN_0 300
#define TARGET_INSN_PER_NEIGHBOR 25
#define TARGET_STACK_BYTES 256
#define TARGET_HEADROOM_PERCENT 5
/* The enforced budgets [instructions, bytes], one set per float ABI (scripts/firmware-test shows the
 * limits this program prints beside the figures): a figure that meets its target is held to the
 * target less the headroom; one that does not is held at least 5 % above what it measures
 * (docs/figures.md), so that growth is caught. Hard float (the Lisa/MX's, -mfloat-abi=hard) passes
 * floats in FPU registers; softfp (the Apogee's) moves them through core registers at every call
 * into the library. */
#if defined(__ARM_PCS_VFP)
#define BUDGET_CIRCLE_INSN_0 329
#define BUDGET_CIRCLE_INSN_4 472
#define BUDGET_WIND_INSN_0 339
#define BUDGET_WIND_INSN_4 486
#define BUDGET_ELLIPSE_INSN_0 362
#define BUDGET_ELLIPSE_INSN_4 509
#define BUDGET_INSN_PER_NEIGHBOR 37
#else
#define BUDGET_CIRCLE_INSN_0 353
#define BUDGET_CIRCLE_INSN_4 513
#define BUDGET_WIND_INSN_0 365
#define BUDGET_WIND_INSN_4 524
#define BUDGET_ELLIPSE_INSN_0 385
#define BUDGET_ELLIPSE_INSN_4 544
#define BUDGET_INSN_PER_NEIGHBOR 40
#endif
#define BUDGET_STACK_BYTES (TARGET_STACK_BYTES * 100 / (100 + TARGET_HEADROOM_PERCENT))
#ifdef BENCH_ELLIPSE
/* bench_ellipse.c: the ellipse tick on semi-axes 160 m x 80 m turned ALPHA clockwise */
#define BENCH_NAME "bench_ellipse"
#define BENCH_CALL gvf_dcf_step_ellipse
#define ELLIPSE_A_M 160.0f
#define ELLIPSE_B_M 80.0f
#define ELLIPSE_ALPHA_RAD 0.5f
#define SIN_ALPHA 0.47942554f /* sin(0.5), cos(0.5): constants, no libm in the image */
#define COS_ALPHA 0.87758256f
#define BUDGET_INSN_0 BUDGET_ELLIPSE_INSN_0
#define BUDGET_INSN_4 BUDGET_ELLIPSE_INSN_4
#elif defined(BENCH_WIND)
/* bench_wind.c: the wind tick, with the wind below and the airspeed unknown */
#define BENCH_NAME "bench_wind"
#define BENCH_CALL gvf_dcf_step_wind
#define BUDGET_INSN_0 BUDGET_WIND_INSN_0
#define BUDGET_INSN_4 BUDGET_WIND_INSN_4
static const gvf_dcf_wind bench_wind = {
    .struct_size = sizeof(gvf_dcf_wind), .east_mps = 4.7f, .north_mps = 1.7f, .airspeed_mps = 13.0f};
#else
#define BENCH_NAME "bench_step"
#define BENCH_CALL gvf_dcf_step
#define BUDGET_INSN_0 BUDGET_CIRCLE_INSN_0
#define BUDGET_INSN_4 BUDGET_CIRCLE_INSN_4
#endif

static const int neighbor_counts[] = {0, 1, 2, 4, 8};
#define N_COUNTS (int)(sizeof neighbor_counts / sizeof neighbor_counts[0])

static gvf_dcf_state state;
static gvf_dcf_tick_input inputs[N_POSITIONS];
/* Designated initialisers (not the init functions), so that the image holds the functions the .text
 * figure counts: step, init, register, phase, default config. */
static gvf_dcf_tick_output output = {.struct_size = sizeof(gvf_dcf_tick_output)};
static volatile gvf_dcf_status sink_status;

/* Positions on a ring of 85 m around (12, -7), flying roughly clockwise at 13 m/s: cos/sin of
 * 16 evenly spaced angles, as constants (no libm on the measured path). */
static const float ring_cos[N_POSITIONS] = {1.0f,         0.92387953f,  0.70710678f,  0.38268343f,
                                            0.0f,         -0.38268343f, -0.70710678f, -0.92387953f,
                                            -1.0f,        -0.92387953f, -0.70710678f, -0.38268343f,
                                            0.0f,         0.38268343f,  0.70710678f,  0.92387953f};

static void make_inputs(uint32_t now_ms)
{
    for (int i = 0; i < N_POSITIONS; i++) {
        float c = ring_cos[i], s = ring_cos[(i + 12) % N_POSITIONS]; /* sin = cos(a - pi/2) */
#ifdef BENCH_ELLIPSE
        /* 6 % outside the ellipse at eccentric angle a, flying its clockwise tangent at about
         * 13 m/s, in the ellipse's axes, then turned back to ENU (x cos + y sin, -x sin + y cos) */
        float x = 1.06f * ELLIPSE_A_M * c, y = 1.06f * ELLIPSE_B_M * s;
        float vx = 0.1f * ELLIPSE_A_M * s + 0.5f, vy = -0.1f * ELLIPSE_B_M * c;
        inputs[i] = (gvf_dcf_tick_input){
            .struct_size = sizeof(gvf_dcf_tick_input),
            .vehicle = {.position_east_m = 12.0f + COS_ALPHA * x + SIN_ALPHA * y,
                        .position_north_m = -7.0f - SIN_ALPHA * x + COS_ALPHA * y,
                        .velocity_east_mps = COS_ALPHA * vx + SIN_ALPHA * vy,
                        .velocity_north_mps = -SIN_ALPHA * vx + COS_ALPHA * vy,
                        .pitch_rad = 0.05f},
            .center_east_m = 12.0f,
            .center_north_m = -7.0f,
            .now_ms = now_ms,
        };
        continue;
#endif
        inputs[i] = (gvf_dcf_tick_input){
            .struct_size = sizeof(gvf_dcf_tick_input),
            .vehicle = {.position_east_m = 12.0f + 85.0f * c,
                        .position_north_m = -7.0f + 85.0f * s,
                        .velocity_east_mps = 13.0f * s + 0.5f, /* clockwise tangent (s, -c) */
                        .velocity_north_mps = -13.0f * c,
                        .pitch_rad = 0.05f},
            .center_east_m = 12.0f,
            .center_north_m = -7.0f,
            .now_ms = now_ms,
        };
    }
}

static void setup(int neighbors, uint32_t now_ms)
{
    gvf_dcf_config config;
    FW_CHECK_EQ("config_default", gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK);
    config.gain_k = 2.0f;
    config.max_neighbors = GVF_DCF_MAX_NEIGHBORS;
    FW_CHECK_EQ("init", gvf_dcf_init(&state, 1, &config), GVF_DCF_STATUS_OK);
#ifdef BENCH_ELLIPSE
    FW_CHECK_EQ("set_ellipse", gvf_dcf_set_ellipse(&state, ELLIPSE_A_M, ELLIPSE_B_M, ELLIPSE_ALPHA_RAD),
                GVF_DCF_STATUS_OK);
#endif
#ifdef BENCH_WIND
    FW_CHECK_EQ("set_wind_bound", gvf_dcf_set_wind_bound(&state, 0.5f), GVF_DCF_STATUS_OK);
    FW_CHECK_EQ("set_wind", gvf_dcf_set_wind(&state, &bench_wind), GVF_DCF_STATUS_OK);
#endif
    for (int j = 0; j < neighbors; j++) {
        uint8_t id = (uint8_t)(2 + j);
        FW_CHECK_EQ("register", gvf_dcf_register_neighbor(&state, id, 0.3f * (float)(j - 3)),
                    GVF_DCF_STATUS_OK);
        FW_CHECK_EQ("phase", gvf_dcf_receive_phase(&state, id, -2.9f + 0.7f * (float)j, now_ms - 100u - 37u * (uint32_t)j),
                    GVF_DCF_STATUS_OK);
    }
}

/* One measured call, out of line so that nothing moves across the counter reads. */
__attribute__((noinline)) static uint32_t measure(const gvf_dcf_tick_input *input)
{
    fw_icount_begin();
    gvf_dcf_status st = BENCH_CALL(&state, input, &output);
    uint32_t n = fw_icount_end();
    sink_status = st;
    return n;
}

/* The budget is judged on mps2-an386 only (both boards count the same instructions; one verdict
 * is enough), so the per-count maxima it needs are kept on that board only. */
#ifdef FW_BOARD_mps2_an386
#define BENCH_CHECK_BUDGET 1
#endif

#ifdef BENCH_CHECK_BUDGET
/* Prints one budget line; under BENCH_ENFORCE_BUDGET an excess is a failed check. */
static int budget(const char *what, uint32_t value, uint32_t limit)
{
    printf("BUDGET %s %s %s: %lu (limit %lu)\n", value <= limit ? "ok" : "over", BENCH_NAME, what,
           (unsigned long)value, (unsigned long)limit);
#ifdef BENCH_ENFORCE_BUDGET
    FW_CHECK_RANGE(what, value, 0, limit);
#endif
    return value > limit;
}

/* Prints one target line: met when the figure leaves the headroom below the target. */
static int target(const char *what, uint32_t value, uint32_t goal)
{
    int met = value * (100u + TARGET_HEADROOM_PERCENT) <= goal * 100u;
    printf("TARGET %s %s %s: %lu (target %lu, met only with %d %% to spare)\n", met ? "met" : "missed", BENCH_NAME,
           what, (unsigned long)value, (unsigned long)goal, TARGET_HEADROOM_PERCENT);
    return !met;
}
#endif

int main(void)
{
    const uint32_t now_ms = 123456u;
    char key[40];
#ifdef BENCH_CHECK_BUDGET
    uint32_t insn[N_COUNTS]; /* worst count per neighbour count, for the budget */
#endif
    make_inputs(now_ms);
#ifdef BENCH_ELLIPSE
    printf("bench_ellipse on %s: instructions per gvf_dcf_step_ellipse call (160 m x 80 m, k = 2)\n", FW_BOARD);
#elif defined(BENCH_WIND)
    printf("bench_wind on %s: instructions per gvf_dcf_step_wind call (r = 80 m, k = 2, 5 m/s of wind)\n", FW_BOARD);
#else
    printf("bench_step on %s: instructions per gvf_dcf_step call (r = 80 m, k = 2)\n", FW_BOARD);
#endif
    printf("  neighbours   max insn   first insn\n");
    for (int c = 0; c < N_COUNTS; c++) {
        int n_nei = neighbor_counts[c];
        setup(n_nei, now_ms);
        uint32_t worst = 0, first = 0;
        for (int i = 0; i < N_POSITIONS; i++) {
            uint32_t n = measure(&inputs[i]);
            FW_CHECK_EQ("step status", sink_status, GVF_DCF_STATUS_OK);
            FW_CHECK_EQ("all neighbours fresh", output.fresh_count, n_nei);
            if (i == 0) first = n;
            if (n > worst) worst = n;
            FW_CHECK_EQ("deterministic count", measure(&inputs[i]), n);
        }
#ifdef BENCH_CHECK_BUDGET
        insn[c] = worst;
#endif
        printf("  %10d %10lu %12lu\n", n_nei, (unsigned long)worst, (unsigned long)first);
        snprintf(key, sizeof key, "step_insn_%d", n_nei);
        fw_result(key, worst);
        snprintf(key, sizeof key, "step_insn_%d_first", n_nei);
        fw_result(key, first);
    }

    setup(8, now_ms);
    uint32_t stack = 0;
    for (int i = 0; i < N_POSITIONS; i++) {
        uint32_t d = FW_STACK_DEPTH(BENCH_CALL(&state, &inputs[i], &output));
        if (d > stack) stack = d;
    }
    FW_CHECK(!fw_stack_overflowed, "no stack overflow");
    printf("  stack used by one call: %lu bytes\n", (unsigned long)stack);
    fw_result("step_stack_bytes", stack);
#ifdef BENCH_ELLIPSE
    /* Tabulating an ellipse (when distributed_elliptical's arguments change): its stack and its
     * instructions, once. */
    uint32_t set_stack = FW_STACK_DEPTH(gvf_dcf_set_ellipse(&state, ELLIPSE_A_M, ELLIPSE_B_M, ELLIPSE_ALPHA_RAD));
    FW_CHECK(!fw_stack_overflowed, "no stack overflow");
    fw_icount_begin();
    gvf_dcf_status set_st = gvf_dcf_set_ellipse(&state, ELLIPSE_A_M, ELLIPSE_B_M, ELLIPSE_ALPHA_RAD);
    uint32_t set_insn = fw_icount_end();
    FW_CHECK_EQ("set_ellipse", set_st, GVF_DCF_STATUS_OK);
    printf("  gvf_dcf_set_ellipse: %lu instructions, %lu bytes of stack\n", (unsigned long)set_insn,
           (unsigned long)set_stack);
    fw_result("set_ellipse_insn", set_insn);
    fw_result("set_ellipse_stack_bytes", set_stack);
#endif
#ifdef BENCH_WIND
    /* Setting the wind (the glue: once a second, when the estimate changes): once. */
    uint32_t wind_stack = FW_STACK_DEPTH(gvf_dcf_set_wind(&state, &bench_wind));
    FW_CHECK(!fw_stack_overflowed, "no stack overflow");
    fw_icount_begin();
    gvf_dcf_status wind_st = gvf_dcf_set_wind(&state, &bench_wind);
    uint32_t wind_insn = fw_icount_end();
    FW_CHECK_EQ("set_wind", wind_st, GVF_DCF_STATUS_OK);
    printf("  gvf_dcf_set_wind: %lu instructions, %lu bytes of stack\n", (unsigned long)wind_insn,
           (unsigned long)wind_stack);
    fw_result("set_wind_insn", wind_insn);
    fw_result("set_wind_stack_bytes", wind_stack);
#endif

#ifdef BENCH_CHECK_BUDGET
    int over = 0, missed = 0;
    over += budget("no neighbour", insn[0], BUDGET_INSN_0);
    over += budget("four neighbours", insn[3], BUDGET_INSN_4);
    for (int c = 1; c < N_COUNTS; c++) {
        uint32_t step = insn[c] > insn[c - 1] ? insn[c] - insn[c - 1] : 0;
        uint32_t per = (step + (uint32_t)(neighbor_counts[c] - neighbor_counts[c - 1]) - 1) /
                       (uint32_t)(neighbor_counts[c] - neighbor_counts[c - 1]);
        snprintf(key, sizeof key, "per extra neighbour %d->%d", neighbor_counts[c - 1], neighbor_counts[c]);
        over += budget(key, per, BUDGET_INSN_PER_NEIGHBOR);
        missed += target(key, per, TARGET_INSN_PER_NEIGHBOR);
    }
    over += budget("stack bytes", stack, BUDGET_STACK_BYTES);
    missed += target("no neighbour", insn[0], TARGET_INSN_0);
    missed += target("stack bytes", stack, TARGET_STACK_BYTES);
    fw_result("budget_over", over);
    fw_result("target_missed", missed);
#endif
    return fw_test_summary(BENCH_NAME);
}
