/* What Paparazzi's autopilot, state, navigation and datalink hold, as the stubs in include/ declare
 * it, for bench_upstream.c (scripts/upstream-bench): plain variables the harness sets, and
 * out-of-line functions where Paparazzi's are out of line.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#include "stubs.h"

struct stub_state stub_state;
struct point waypoints[STUB_N_WAYPOINTS];
uint8_t horizontal_mode;
uint8_t lateral_mode;
float h_ctl_roll_setpoint;
float h_ctl_roll_max_setpoint = 0.7f; /* the airframe's H_CTL_ROLL_MAX_SETPOINT [rad] (about 40 deg) */
uint8_t v_ctl_mode;
uint8_t v_ctl_speed_mode;
float v_ctl_climb_setpoint;
struct stub_channel stub_default_channel;
struct stub_device stub_default_device;

uint32_t stub_time_ms;
uint8_t stub_ap_mode = AP_MODE_AUTO2;
unsigned stub_theta_sends;
unsigned stub_state_conversions;
uint8_t stub_last_theta_receiver;

uint8_t autopilot_get_mode(void)
{
    return stub_ap_mode;
}

uint32_t get_sys_time_msec(void)
{
    return stub_time_ms;
}

void stub_state_convert(uint32_t bit)
{
    /* the harness sets every value it declares valid; a read of another is counted, and fails */
    stub_state_conversions++;
    stub_state.status |= bit;
}

void pprzlink_msg_send_DCF_THETA(struct pprzlink_msg *msg, float *theta)
{
    (void)theta;
    stub_theta_sends++;
    stub_last_theta_receiver = msg->receiver_id;
}

bool nav_approaching_xy(float x, float y, float from_x, float from_y, float approaching_time)
{
    (void)x, (void)y, (void)from_x, (void)from_y, (void)approaching_time;
    return false;
}
