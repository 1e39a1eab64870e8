/* Firmware benchmark of upstream Paparazzi's C, built from a Paparazzi tree by scripts/upstream-bench:
 * the per-tick work of upstream's DCF module, distributed_circular(wp) (dcf.c: the neighbours' phase
 * errors and the radius they command, then the GVF ellipse, here a circle, that gvf.c / the 2025
 * nav_ellipse.c fly: the field, its control and the roll command), measured as bench_step.c measures
 * gvf_dcf_step:
 *   - instructions per call (QEMU -icount shift=10 + SysTick, calibrated; a count includes the
 *     call's `bl`) with 0, 1, 2, 4 and 8 fresh neighbours, the largest over the same 16 positions
 *     on a ring of 85 m around (12, -7), flying clockwise at 13 m/s; r = 80 m, k = 2;
 *   - stack bytes used by one call (painted stack, deepest overwritten word), with 8 neighbours.
 * Not counted: the DCF_THETA broadcast dcf.c sends every DCF_BROADTIME (a warm-up tick sends it, so
 * the measured ticks at the same time do not; its cost is the transport's), as the glue's sending is
 * not in gvf_dcf_step's count either.
 * Every measured call is checked: the radius it commands (gvf_trajectory.p[2]) must be the DCF law's
 * r - s k sum_i(wrap(theta - theta_i) - s sigma_i) over the fresh neighbours, computed here in
 * double from the phases sent; the GVF must have flown that circle and written the roll command of
 * the GVF circle law, computed here in double too (with no neighbour, a right turn: the vehicle is
 * outside the clockwise circle).
 * RESULT keys: step_insn_N (max), step_insn_N_first, step_stack_bytes, radius_checks.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include <math.h>
#include <stdint.h>

#include "fw.h"
#include "stubs.h"
#include "modules/multi/dcf/dcf.h"
#include "modules/guidance/gvf/gvf.h"

#define N_POSITIONS 16
#define BENCH_WP 1
#define CENTER_EAST_M 12.0f
#define CENTER_NORTH_M -7.0f
#define RADIUS_M 80.0f
#define GAIN_K 2.0f
#define RADIUS_TOLERANCE_M 1e-3
#define DECIDEG_PER_RAD (1800.0 / 3.14159265358979323846)

#if DCF_MAX_NEIGHBORS < 8
#error "build with -DDCF_MAX_NEIGHBORS=8 (scripts/upstream-bench does)"
#endif

static const int neighbor_counts[] = {0, 1, 2, 4, 8};
#define N_COUNTS (int)(sizeof neighbor_counts / sizeof neighbor_counts[0])

static const float ring_cos[N_POSITIONS] = {1.0f,         0.92387953f,  0.70710678f,  0.38268343f,
                                            0.0f,         -0.38268343f, -0.70710678f, -0.92387953f,
                                            -1.0f,        -0.92387953f, -0.70710678f, -0.38268343f,
                                            0.0f,         0.38268343f,  0.70710678f,  0.92387953f};

static volatile bool sink_result;
static unsigned radius_checks;

/* neighbour j as bench_step.c registers it: desired separation and the phase it sent [rad] */
static float desired_rad(int j) { return 0.3f * (float)(j - 3); }
static float phase_rad(int j) { return -2.9f + 0.7f * (float)j; }

/* The vehicle at position i, as Paparazzi's state holds it. */
static void set_position(int i)
{
    float c = ring_cos[i], s = ring_cos[(i + 12) % N_POSITIONS]; /* sin = cos(a - pi/2) */
    float ve = 13.0f * s + 0.5f, vn = -13.0f * c;                /* clockwise tangent (s, -c) */
    stub_state.pos = (struct EnuCoor_f){CENTER_EAST_M + 85.0f * c, CENTER_NORTH_M + 85.0f * s, 50.0f};
    stub_state.speed = (struct EnuCoor_f){ve, vn, 0.0f};
    stub_state.h_speed_norm = sqrtf(ve * ve + vn * vn);
    stub_state.h_speed_dir = atan2f(ve, vn);
    stub_state.eulers = (struct FloatEulers){0.0f, 0.05f, stub_state.h_speed_dir};
    stub_state.status = STUB_POS_ENU_F | STUB_SPEED_HNORM_F | STUB_SPEED_HDIR_F | STUB_SPEED_ENU_F | STUB_EULERS_F;
}

/* A fresh formation of `neighbors`, registered and heard through dcf.c's own datalink handlers. */
static void setup(int neighbors, uint32_t now_ms)
{
    gvf_init();
    dcf_init();
    dcf_control.k = GAIN_K;
    dcf_control.radius = RADIUS_M;
    waypoints[BENCH_WP] = (struct point){CENTER_EAST_M, CENTER_NORTH_M, 50.0f};
    for (int j = 0; j < neighbors; j++) {
        uint8_t id = (uint8_t)(2 + j);
        struct stub_dl_msg reg = {.sender_id = 0, .ac_id = AC_ID, .nei_id = id,
                                  .desired_sigma = (int16_t)lrint(desired_rad(j) * DECIDEG_PER_RAD)};
        parseRegTable((uint8_t *)&reg);
        struct stub_dl_msg theta = {.sender_id = id, .theta = phase_rad(j)};
        stub_time_ms = now_ms - 100u - 37u * (uint32_t)j;
        parseThetaTable((uint8_t *)&theta);
    }
    stub_time_ms = now_ms;
    /* the warm-up tick: sends this vehicle's phase to each neighbour (then not again at this time) */
    set_position(0);
    stub_theta_sends = 0;
    FW_CHECK(distributed_circular(BENCH_WP), "warm-up tick");
    FW_CHECK_EQ("warm-up tick sends the phase to every neighbour", stub_theta_sends, neighbors);
    stub_theta_sends = 0;
}

/* One measured call, out of line so that nothing moves across the counter reads. */
__attribute__((noinline)) static uint32_t measure(void)
{
    fw_icount_begin();
    bool r = distributed_circular(BENCH_WP);
    uint32_t n = fw_icount_end();
    sink_result = r;
    return n;
}

/* The roll command [rad] of the GVF circle law (de Marina et al.: the guiding vector field of
 * phi = |p - c|^2 / r^2 - 1, its direction's rate along the velocity, the coordinated turn),
 * computed in double for the vehicle as the harness set it, clamped to the roll bound. */
static double gvf_circle_roll(double radius, double s)
{
    const double ke = 1.0, kn = 1.0, g = 9.806; /* the defaults GVF_ELLIPSE_KE/KN, GVF_GRAVITY */
    double dx = (double)stub_state.pos.x - CENTER_EAST_M, dy = (double)stub_state.pos.y - CENTER_NORTH_M;
    double speed = stub_state.h_speed_norm, course = stub_state.h_speed_dir;
    double vx = speed * sin(course), vy = speed * cos(course), r2 = radius * radius, h = 2.0 / r2;
    double e = (dx * dx + dy * dy) / r2 - 1.0, nx = 2.0 * dx / r2, ny = 2.0 * dy / r2;
    double pdx = s * ny - ke * e * nx, pdy = -s * nx - ke * e * ny; /* tangent - ke e n */
    double nv = nx * vx + ny * vy;
    double pddx = -ke * nv * nx + (-ke * e * h) * vx + s * h * vy; /* its rate along v (H = h I) */
    double pddy = -ke * nv * ny - s * h * vx - (ke * e * h) * vy;
    double norm = sqrt(pdx * pdx + pdy * pdy), mdx = pdx / norm, mdy = pdy / norm;
    double omega_d = (mdx * pddy - mdy * pddx) / norm;       /* the unit direction's turn rate */
    double omega = omega_d + kn * (sin(course) * mdy - cos(course) * mdx);
    double roll = -atan(omega * speed / g / cos((double)stub_state.eulers.theta));
    double bound = h_ctl_roll_max_setpoint;
    return roll > bound ? bound : roll < -bound ? -bound : roll;
}

/* The tick at position i with `neighbors` did what upstream's law says (see the top). */
static void check_tick(int i, int neighbors)
{
    double x = (double)stub_state.pos.x - CENTER_EAST_M, y = (double)stub_state.pos.y - CENTER_NORTH_M;
    double theta = atan2(y, x), s = (double)gvf_control.s, u = 0.0;
    for (int j = 0; j < neighbors; j++) {
        int16_t phase_dd = dcf_tables.tableNei[j][1], sigma_dd = dcf_tables.tableNei[j][2];
        FW_CHECK_EQ("neighbour registered", dcf_tables.tableNei[j][0], 2 + j);
        FW_CHECK_NEAR("phase as received [0.1 deg]", phase_dd, phase_rad(j) * DECIDEG_PER_RAD, 1.0);
        FW_CHECK_NEAR("separation as registered [0.1 deg]", sigma_dd, desired_rad(j) * DECIDEG_PER_RAD, 0.5);
        FW_CHECK_EQ("neighbour fresh: its age", dcf_tables.tableNei[j][3], 100 + 37 * j);
        double d = theta - phase_dd / DECIDEG_PER_RAD;
        u += atan2(sin(d), cos(d)) - s * (sigma_dd / DECIDEG_PER_RAD);
    }
    double radius = RADIUS_M - s * GAIN_K * u;
    FW_CHECK_NEAR("radius command = the DCF law's", gvf_trajectory.p[2], radius, RADIUS_TOLERANCE_M);
    FW_CHECK_NEAR("a circle: both semi-axes", gvf_trajectory.p[3], radius, RADIUS_TOLERANCE_M);
    FW_CHECK_NEAR("around the waypoint (east)", gvf_trajectory.p[0], CENTER_EAST_M, 0.0);
    FW_CHECK_NEAR("around the waypoint (north)", gvf_trajectory.p[1], CENTER_NORTH_M, 0.0);
    FW_CHECK_EQ("GVF flies a circle", horizontal_mode, HORIZONTAL_MODE_CIRCLE);
    FW_CHECK_EQ("roll control", lateral_mode, LATERAL_MODE_ROLL);
    FW_CHECK_RANGE("roll command within its bound", h_ctl_roll_setpoint, -h_ctl_roll_max_setpoint,
                   h_ctl_roll_max_setpoint);
    FW_CHECK_NEAR("roll command = the GVF circle law's", h_ctl_roll_setpoint, gvf_circle_roll(radius, s), 1e-4);
    if (neighbors == 0) FW_CHECK_RANGE("outside the clockwise circle: turn right", h_ctl_roll_setpoint, 1e-3, 1.0);
    FW_CHECK_EQ("no state read the harness did not set", stub_state_conversions, 0);
    FW_CHECK_EQ("no broadcast in a measured tick", stub_theta_sends, 0);
    radius_checks++;
}

int main(void)
{
    /* each formation a second after the last: its warm-up tick broadcasts (DCF_BROADTIME is 200 ms) */
    uint32_t now_ms = 123456u;
    char key[40];
    printf("bench_upstream on %s: instructions per distributed_circular call (r = 80 m, k = 2)\n", FW_BOARD);
    printf("  neighbours   max insn   first insn\n");
    for (int c = 0; c < N_COUNTS; c++) {
        int n_nei = neighbor_counts[c];
        now_ms += 1000u;
        setup(n_nei, now_ms);
        uint32_t worst = 0, first = 0;
        for (int i = 0; i < N_POSITIONS; i++) {
            set_position(i);
            lateral_mode = LATERAL_MODE_MANUAL;
            horizontal_mode = HORIZONTAL_MODE_WAYPOINT;
            h_ctl_roll_setpoint = 1000.0f; /* out of bound: a tick that writes none fails check_tick */
            uint32_t n = measure();
            FW_CHECK(sink_result, "distributed_circular returns true");
            check_tick(i, n_nei);
            if (i == 0) first = n;
            if (n > worst) worst = n;
            FW_CHECK_EQ("deterministic count", measure(), n);
        }
        printf("  %10d %10lu %12lu\n", n_nei, (unsigned long)worst, (unsigned long)first);
        snprintf(key, sizeof key, "step_insn_%d", n_nei);
        fw_result(key, worst);
        snprintf(key, sizeof key, "step_insn_%d_first", n_nei);
        fw_result(key, first);
    }

    now_ms += 1000u;
    setup(8, now_ms);
    uint32_t stack = 0;
    for (int i = 0; i < N_POSITIONS; i++) {
        set_position(i);
        uint32_t d = FW_STACK_DEPTH(distributed_circular(BENCH_WP));
        if (d > stack) stack = d;
    }
    FW_CHECK(!fw_stack_overflowed, "no stack overflow");
    printf("  stack used by one call: %lu bytes\n", (unsigned long)stack);
    fw_result("step_stack_bytes", stack);
    fw_result("radius_checks", radius_checks);
    return fw_test_summary("bench_upstream");
}
