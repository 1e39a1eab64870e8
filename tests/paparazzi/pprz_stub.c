/*
 * Host test harness of the gvf_dcf Paparazzi glue (see pprz_stub.h).
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include "pprz_stub.h"

#include <math.h>
#include <string.h>

#include "gvf_dcf_pprz.h"
#include "pprzlink/dl_protocol.h"

unsigned check_failures;

int check_summary(const char *program)
{
  if (check_failures != 0) {
    fprintf(stderr, "%s: %u check(s) FAILED\n", program, check_failures);
    return 1;
  }
  printf("%s: all checks passed\n", program);
  return 0;
}

/* ------------------------------------------------------------ Paparazzi globals */
float h_ctl_roll_setpoint;
float h_ctl_roll_max_setpoint = 0.6f;
uint8_t lateral_mode;
struct point waypoints[STUB_NB_WAYPOINT];

struct EnuCoor_f stub_state_pos_enu;
struct EnuCoor_f stub_state_speed_enu;
struct FloatVect2 stub_state_wind_ne;
float stub_state_airspeed;
struct FloatEulers stub_state_eulers;

struct stub_transport stub_tp;
struct stub_link stub_uart;
struct periodic_telemetry stub_periodic_telemetry;

uint32_t stub_time_ms;
uint8_t stub_ap_mode = AP_MODE_MANUAL;

uint32_t get_sys_time_msec(void)
{
  return stub_time_ms;
}

uint8_t autopilot_get_mode(void)
{
  return stub_ap_mode;
}

/* ------------------------------------------------------------ telemetry registry */
#define STUB_MAX_CB 8
static struct {
  uint16_t id;
  telemetry_cb cb;
} registry[STUB_MAX_CB];
static unsigned registry_count;

bool register_periodic_telemetry(struct periodic_telemetry *_pt, uint16_t _id, telemetry_cb _cb)
{
  if (_pt != DefaultPeriodic || _cb == NULL || registry_count >= STUB_MAX_CB) {
    return false;
  }
  registry[registry_count].id = _id;
  registry[registry_count].cb = _cb;
  registry_count++;
  return true;
}

bool stub_telemetry_send(uint16_t id)
{
  bool sent = false;
  unsigned i;
  for (i = 0; i < registry_count; i++) {
    if (registry[i].id == id) {
      registry[i].cb(&stub_tp.trans_tx, &stub_uart.device);
      sent = true;
    }
  }
  return sent;
}

/* ------------------------------------------------------------ captured messages */
struct stub_theta_tx stub_theta_tx[STUB_MAX_THETA_TX];
unsigned stub_theta_tx_count;
bool stub_print_frames;
bool stub_print_gvf;

int16_t stub_dcf_table[64];
int16_t stub_dcf_errors[16];
uint8_t stub_dcf_nb_table, stub_dcf_nb_errors;
unsigned stub_dcf_count;

struct stub_gvf_msg stub_gvf;
unsigned stub_gvf_count;
uint8_t stub_gvf_frame[128];
size_t stub_gvf_frame_len;

char stub_info_last[256];
unsigned stub_info_count;

static void check_channel(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, const char *what)
{
  CHECK_TRUE(trans == &stub_tp.trans_tx, what);
  CHECK_TRUE(dev == &stub_uart.device, what);
  CHECK_EQ_INT(ac_id, AC_ID, what);
}

void pprz_msg_send_DCF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                       uint8_t nb_table, int16_t *_table, uint8_t nb_errors, int16_t *_errors)
{
  check_channel(trans, dev, ac_id, "DCF channel");
  CHECK_TRUE(nb_table <= 64 && nb_errors <= 16, "DCF array sizes");
  if (nb_table > 64 || nb_errors > 16) {
    return;
  }
  memcpy(stub_dcf_table, _table, nb_table * sizeof(int16_t));
  memcpy(stub_dcf_errors, _errors, nb_errors * sizeof(int16_t));
  stub_dcf_nb_table = nb_table;
  stub_dcf_nb_errors = nb_errors;
  stub_dcf_count++;
}

static size_t put_float(uint8_t *out, size_t at, float v)
{
  uint32_t bits;
  memcpy(&bits, &v, sizeof(bits));
  out[at] = (uint8_t)(bits & 0xFF);
  out[at + 1] = (uint8_t)((bits >> 8) & 0xFF);
  out[at + 2] = (uint8_t)((bits >> 16) & 0xFF);
  out[at + 3] = (uint8_t)(bits >> 24);
  return at + 4;
}

/* records the fields, encodes the frame the generated code would send, and reads omega_d back with
 * the generated getter where there is one */
static void record_gvf(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, float *_error,
                       uint8_t *_traj, int8_t *_s, float *_ke, uint8_t nb_p, float *_p, const float *extra)
{
  uint8_t payload[128];
  size_t at = 0;
  unsigned i;
  check_channel(trans, dev, ac_id, "GVF channel");
  CHECK_TRUE(nb_p <= 8, "GVF p size");
  if (nb_p > 8) {
    return;
  }
  stub_gvf.fields = extra != NULL ? 10 : 5;
  stub_gvf.error = *_error;
  stub_gvf.traj = *_traj;
  stub_gvf.s = *_s;
  stub_gvf.ke = *_ke;
  stub_gvf.nb_p = nb_p;
  memcpy(stub_gvf.p, _p, nb_p * sizeof(float));
  /* NaN where the older message has no field */
  stub_gvf.error_n = extra != NULL ? extra[0] : NAN;
  stub_gvf.n_norm = extra != NULL ? extra[1] : NAN;
  stub_gvf.t_norm = extra != NULL ? extra[2] : NAN;
  stub_gvf.omega_d = extra != NULL ? extra[3] : NAN;
  stub_gvf.omega = extra != NULL ? extra[4] : NAN;
  stub_gvf_count++;

  at = put_float(payload, at, *_error);
  payload[at++] = *_traj;
  payload[at++] = (uint8_t)*_s;
  at = put_float(payload, at, *_ke);
  payload[at++] = nb_p;
  for (i = 0; i < nb_p; i++) {
    at = put_float(payload, at, _p[i]);
  }
  if (extra != NULL) {
    for (i = 0; i < 5; i++) {
      at = put_float(payload, at, extra[i]);
    }
  }
  stub_gvf_frame_len = pprz_v2_encode(stub_gvf_frame, sizeof(stub_gvf_frame), ac_id, 0, PPRZ_CLASS_TELEMETRY,
                                      0, PPRZ_MSG_ID_GVF, payload, (uint8_t)at);
  CHECK_TRUE(stub_gvf_frame_len != 0, "GVF frame fits");
#ifdef DL_GVF_omega_d
  {
    /* buf at SENDER, as the generated getters take it */
    float omega_d = DL_GVF_omega_d(&stub_gvf_frame[2]);
    CHECK_TRUE(extra != NULL && memcmp(&omega_d, &extra[3], sizeof(omega_d)) == 0,
               "GVF omega_d read back by its getter");
  }
#endif
  if (stub_print_gvf) {
    printf("GVF %u ", (unsigned)stub_time_ms);
    for (i = 0; i < stub_gvf_frame_len; i++) {
      printf("%02x", stub_gvf_frame[i]);
    }
    printf("\n");
  }
}

#if STUB_PPRZLINK_GVF_FIELDS == 10
void pprz_msg_send_GVF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                       float *_error, uint8_t *_traj, int8_t *_s, float *_ke, uint8_t nb_p,
                       float *_p, float *_error_n, float *_n_norm, float *_t_norm,
                       float *_omega_d, float *_omega)
{
  float extra[5];
  extra[0] = *_error_n;
  extra[1] = *_n_norm;
  extra[2] = *_t_norm;
  extra[3] = *_omega_d;
  extra[4] = *_omega;
  record_gvf(trans, dev, ac_id, _error, _traj, _s, _ke, nb_p, _p, extra);
}
#else
void pprz_msg_send_GVF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                       float *_error, uint8_t *_traj, int8_t *_s, float *_ke, uint8_t nb_p,
                       float *_p)
{
  record_gvf(trans, dev, ac_id, _error, _traj, _s, _ke, nb_p, _p, NULL);
}
#endif

void pprz_msg_send_INFO_MSG(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                            uint8_t nb_msg, char *_msg)
{
  check_channel(trans, dev, ac_id, "INFO_MSG channel");
  memcpy(stub_info_last, _msg, nb_msg);
  stub_info_last[nb_msg] = '\0';
  stub_info_count++;
  printf("INFO_MSG %s\n", stub_info_last);
}

void pprzlink_msg_send_DCF_THETA(struct pprzlink_msg *msg, float *_theta)
{
  check_channel(msg->trans, msg->dev, msg->sender_id, "DCF_THETA channel");
  if (stub_theta_tx_count < STUB_MAX_THETA_TX) {
    struct stub_theta_tx *tx = &stub_theta_tx[stub_theta_tx_count++];
    tx->t_ms = stub_time_ms;
    tx->sender = msg->sender_id;
    tx->receiver = msg->receiver_id;
    tx->component = msg->component_id;
    tx->theta = *_theta;
  }
  if (stub_print_frames) {
    uint8_t frame[16];
    size_t n = stub_frame_theta(frame, sizeof(frame), msg->sender_id, msg->receiver_id, *_theta);
    size_t i;
    printf("TX %u ", (unsigned)stub_time_ms);
    for (i = 0; i < n; i++) {
      printf("%02x", frame[i]);
    }
    printf("\n");
  }
}

/* ------------------------------------------------------------ simulated aircraft */
struct stub_aircraft stub_ac;

void stub_start_example(void)
{
  waypoints[WP_HOME].x = 0.f;
  waypoints[WP_HOME].y = 0.f;
  waypoints[WP_CIRCLE].x = 30.f;
  waypoints[WP_CIRCLE].y = -20.f;
  waypoints[WP_STDBY].x = 70.f;
  waypoints[WP_STDBY].y = -10.f;
  stub_time_ms = 1000;
  gvf_dcf_pprz_init();
  stub_ap_mode = AP_MODE_AUTO2;
}

void stub_sim_reset(double x, double y, double course, double speed)
{
  memset(&stub_ac, 0, sizeof(stub_ac));
  dcf_model_start(&stub_ac.body, x, y, course);
  stub_ac.model.airspeed_mps = speed;
  stub_ac.model.dt_s = 0.001;
  stub_ac.model.roll_alpha = dcf_model_roll_alpha(0.2, stub_ac.model.dt_s);
  stub_ac.model.roll_max_rad = 1.5;
  stub_sim_publish();
}

void stub_sim_publish(void)
{
  double ve, vn;
  dcf_model_ground_velocity(&stub_ac.body, &stub_ac.model, &ve, &vn);
  stub_state_pos_enu.x = (float)stub_ac.body.east_m;
  stub_state_pos_enu.y = (float)stub_ac.body.north_m;
  stub_state_pos_enu.z = 100.f;
  stub_state_speed_enu.x = (float)ve;
  stub_state_speed_enu.y = (float)vn;
  stub_state_speed_enu.z = 0.f;
  stub_state_eulers.phi = (float)stub_ac.body.roll_rad;
  stub_state_eulers.theta = (float)stub_ac.pitch;
  stub_state_eulers.psi = (float)dcf_model_heading_rad(&stub_ac.body);
}

void stub_reference_vehicle(struct gvf_dcf_vehicle *vehicle)
{
  vehicle->position_east_m = stub_state_pos_enu.x;
  vehicle->position_north_m = stub_state_pos_enu.y;
  vehicle->velocity_east_mps = stub_state_speed_enu.x;
  vehicle->velocity_north_mps = stub_state_speed_enu.y;
  vehicle->pitch_rad = stub_state_eulers.theta;
}

void stub_sim_advance(uint32_t dt_ms)
{
  uint32_t t;
  for (t = 0; t < dt_ms; t++) {
    double target = (stub_ap_mode == AP_MODE_AUTO2) ? (double)h_ctl_roll_setpoint : stub_ac.manual_roll;
    dcf_model_advance(&stub_ac.body, &stub_ac.model, target);
  }
  stub_time_ms += dt_ms;
  stub_sim_publish();
}

/* ------------------------------------------------------------ pprzlink v2 frames */
size_t pprz_v2_encode(uint8_t *out, size_t cap, uint8_t sender, uint8_t receiver, uint8_t class_id,
                      uint8_t component_id, uint8_t msg_id, const uint8_t *payload, uint8_t payload_len)
{
  size_t len = (size_t)payload_len + 8;
  uint8_t ck_a = 0, ck_b = 0;
  size_t i;
  if (len > 255 || len > cap) {
    return 0;
  }
  out[0] = PPRZ_STX;
  out[1] = (uint8_t)len;
  out[2] = sender;
  out[3] = receiver;
  out[4] = (uint8_t)((class_id & 0x0F) | ((component_id & 0x0F) << 4));
  out[5] = msg_id;
  memcpy(&out[6], payload, payload_len);
  for (i = 1; i < len - 2; i++) {
    ck_a = (uint8_t)(ck_a + out[i]);
    ck_b = (uint8_t)(ck_b + ck_a);
  }
  out[len - 2] = ck_a;
  out[len - 1] = ck_b;
  return len;
}

int pprz_v2_check(const uint8_t *frame, size_t len)
{
  uint8_t ck_a = 0, ck_b = 0;
  size_t i;
  if (len < 8 || frame[0] != PPRZ_STX || frame[1] != len) {
    return 0;
  }
  for (i = 1; i < len - 2; i++) {
    ck_a = (uint8_t)(ck_a + frame[i]);
    ck_b = (uint8_t)(ck_b + ck_a);
  }
  return frame[len - 2] == ck_a && frame[len - 1] == ck_b;
}

size_t stub_frame_reg_table(uint8_t *out, size_t cap, uint8_t sender, uint8_t ac_id, uint8_t nei_id,
                            int16_t desired_sigma)
{
  uint16_t bits = (uint16_t)desired_sigma;
  uint8_t payload[4];
  payload[0] = ac_id;
  payload[1] = nei_id;
  payload[2] = (uint8_t)(bits & 0xFF);
  payload[3] = (uint8_t)(bits >> 8);
  /* forwarded by the server to the aircraft named in ac_id */
  return pprz_v2_encode(out, cap, sender, ac_id, PPRZ_CLASS_DATALINK, 0, PPRZ_MSG_ID_DCF_REG_TABLE,
                        payload, sizeof(payload));
}

size_t stub_frame_theta(uint8_t *out, size_t cap, uint8_t sender, uint8_t receiver, float theta)
{
  uint32_t bits;
  uint8_t payload[4];
  memcpy(&bits, &theta, sizeof(bits));
  payload[0] = (uint8_t)(bits & 0xFF);
  payload[1] = (uint8_t)((bits >> 8) & 0xFF);
  payload[2] = (uint8_t)((bits >> 16) & 0xFF);
  payload[3] = (uint8_t)(bits >> 24);
  return pprz_v2_encode(out, cap, sender, receiver, PPRZ_CLASS_TELEMETRY, 0, PPRZ_MSG_ID_DCF_THETA,
                        payload, sizeof(payload));
}

int stub_datalink_receive(const uint8_t *frame, size_t len)
{
  /* the frame is copied one byte past an 8-byte boundary, so that SENDER (buf[0]) is at an odd address
   * and the payload (buf[4]) is odd as well: no multi-byte field is aligned by luck */
  static union {
    uint8_t bytes[8 + 256];
    uint64_t align;
  } rx_buf;
  uint8_t *rx = rx_buf.bytes;
  uint8_t *buf;
  uint8_t class_id, msg_id;
  if (!pprz_v2_check(frame, len)) {
    return 0;
  }
  memcpy(&rx[1], frame, len);
  buf = &rx[1 + 2]; /* STX, LEN stripped: buf[0] is SENDER, as in generated code */
  CHECK_TRUE(((uintptr_t)&buf[4]) % 2u == 1u, "the payload handed to the glue is misaligned");
  class_id = buf[2] & 0x0F;
  msg_id = buf[3];
  /* the module XML's datalink bindings */
  if (class_id == PPRZ_CLASS_DATALINK && msg_id == PPRZ_MSG_ID_DCF_REG_TABLE) {
    gvf_dcf_pprz_parse_reg_table(buf);
    return 1;
  }
  if (class_id == PPRZ_CLASS_TELEMETRY && msg_id == PPRZ_MSG_ID_DCF_THETA) {
    gvf_dcf_pprz_parse_theta(buf);
    return 1;
  }
  return 0;
}
