/*
 * Host test harness of the gvf_dcf Paparazzi glue: the state behind the Paparazzi stubs in
 * include/, a small simulated fixed-wing aircraft, capture of every message the glue sends, a
 * pprzlink v2 frame encoder and a datalink dispatcher that hands frames to the glue's handlers as
 * Paparazzi's generated code does (buf pointing at SENDER).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZ_STUB_H
#define PPRZ_STUB_H

#include <stddef.h>
#include <stdio.h>

#include "std.h"
#include "gvf_dcf.h"
#include "aircraft_model.h"
#include "state.h"
#include "autopilot.h"
#include "firmwares/fixedwing/stabilization/stabilization_attitude.h"
#include "firmwares/fixedwing/autopilot_firmware.h"
#include "modules/nav/common_nav.h"
#include "mcu_periph/sys_time.h"
#include "modules/datalink/downlink.h"
#include "modules/datalink/telemetry.h"

/* ------------------------------------------------------------ checks */
extern unsigned check_failures;

#define CHECK_TRUE(cond, what) do { \
    if (!(cond)) { \
      fprintf(stderr, "FAIL %s:%d: %s (%s)\n", __FILE__, __LINE__, what, #cond); \
      check_failures++; \
    } \
  } while (0)

#define CHECK_EQ_INT(actual, expected, what) do { \
    long long a_ = (long long)(actual), e_ = (long long)(expected); \
    if (a_ != e_) { \
      fprintf(stderr, "FAIL %s:%d: %s: actual %lld, expected %lld\n", __FILE__, __LINE__, what, a_, e_); \
      check_failures++; \
    } \
  } while (0)

#define CHECK_NEAR(actual, expected, tol, what) do { \
    double a_ = (double)(actual), e_ = (double)(expected); \
    if (!(a_ - e_ <= (tol) && e_ - a_ <= (tol))) { \
      fprintf(stderr, "FAIL %s:%d: %s: actual %.6f, expected %.6f (tolerance %g)\n", __FILE__, __LINE__, \
              what, a_, e_, (double)(tol)); \
      check_failures++; \
    } \
  } while (0)

/* prints the summary and returns the exit status */
int check_summary(const char *program);

/* ------------------------------------------------------------ autopilot, clock, flight plan */
extern uint32_t stub_time_ms;
extern uint8_t stub_ap_mode;
#define STUB_NB_WAYPOINT 4
#define WP_HOME 0
#define WP_CIRCLE 1
#define WP_STDBY 2
/* the test programs' start: waypoints HOME (0, 0), CIRCLE (30, -20), STDBY (70, -10) [m], the clock
 * at 1000 ms, the module initialised, the autopilot in AUTO2 */
void stub_start_example(void);

/* ------------------------------------------------------------ simulated aircraft */
struct stub_aircraft {
  dcf_model_aircraft body; /* position, heading, roll: the simulator's model (sim/model/aircraft_model.h) */
  dcf_model_params model;  /* airspeed (no wind: the ground speed), 0.2 s roll lag, 1 ms steps */
  double pitch;            /* [rad] */
  double manual_roll;      /* roll flown outside AUTO2 [rad] */
};
extern struct stub_aircraft stub_ac;

void stub_sim_reset(double x, double y, double course, double speed);
/* writes the aircraft into the state the stateGet* functions read */
void stub_sim_publish(void);
/* flies dt_ms: the roll follows h_ctl_roll_setpoint in AUTO2, manual_roll otherwise */
void stub_sim_advance(uint32_t dt_ms);
/* the published state as the library's vehicle input (what the glue hands over), for reference
 * computations in the tests */
void stub_reference_vehicle(struct gvf_dcf_vehicle *vehicle);

/* ------------------------------------------------------------ captured messages */
#define STUB_MAX_THETA_TX 8192
struct stub_theta_tx {
  uint32_t t_ms;
  uint8_t sender, receiver, component;
  float theta;
};
extern struct stub_theta_tx stub_theta_tx[STUB_MAX_THETA_TX];
extern unsigned stub_theta_tx_count;
/* print every DCF_THETA sent as "TX <ms> <frame hex>" */
extern bool stub_print_frames;
/* print every GVF sent as "GVF <ms> <frame hex>" */
extern bool stub_print_gvf;

extern int16_t stub_dcf_table[64];
extern int16_t stub_dcf_errors[16];
extern uint8_t stub_dcf_nb_table, stub_dcf_nb_errors;
extern unsigned stub_dcf_count;

struct stub_gvf_msg {
  unsigned fields; /* 5 or 10: the GVF message of the pprzlink the program was built against */
  float error;
  uint8_t traj;
  int8_t s;
  float ke;
  uint8_t nb_p;
  float p[8];
  float error_n, n_norm, t_norm, omega_d, omega; /* NaN with the 5-field message */
};
extern struct stub_gvf_msg stub_gvf;
extern unsigned stub_gvf_count;
/* the last GVF message as a pprzlink v2 frame (see stub_print_gvf) */
extern uint8_t stub_gvf_frame[128];
extern size_t stub_gvf_frame_len;

extern char stub_info_last[256];
extern unsigned stub_info_count;

/* calls the callbacks registered for telemetry message `id`; false if none */
bool stub_telemetry_send(uint16_t id);

/* ------------------------------------------------------------ pprzlink v2 frames */
#define PPRZ_STX 0x99
#define PPRZ_CLASS_TELEMETRY 1
#define PPRZ_CLASS_DATALINK 2

/* encodes a frame into out (cap bytes), returns its length (0 if it does not fit) */
size_t pprz_v2_encode(uint8_t *out, size_t cap, uint8_t sender, uint8_t receiver, uint8_t class_id,
                      uint8_t component_id, uint8_t msg_id, const uint8_t *payload, uint8_t payload_len);
/* 1 if frame[0..len) is a well-formed v2 frame with good checksums */
int pprz_v2_check(const uint8_t *frame, size_t len);

size_t stub_frame_reg_table(uint8_t *out, size_t cap, uint8_t sender, uint8_t ac_id, uint8_t nei_id,
                            int16_t desired_sigma);
size_t stub_frame_theta(uint8_t *out, size_t cap, uint8_t sender, uint8_t receiver, float theta);

/* hands a received frame to the module's datalink handler as the generated code does; returns 1 if
 * a handler was called, 0 for a bad or unbound frame */
int stub_datalink_receive(const uint8_t *frame, size_t len);

#endif
