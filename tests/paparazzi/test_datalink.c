/*
 * gvf_dcf Paparazzi glue: datalink handlers, DCF telemetry and GCS settings, fed with real pprzlink
 * v2 frames. Built with -DAC_ID=2 -DDCF_GAIN_K=1.f (so that four neighbours fit the confinement
 * condition and the fifth hits the table limit) and -DPERIODIC_TELEMETRY=1.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#include <math.h>
#include <string.h>

#include "pprz_stub.h"
#include "gvf_dcf_pprz.h"

#define PI_F 3.14159265358979f
#define DECIDEG(rad) ((rad) * 1800.0 / 3.14159265358979)

static uint8_t frame[64];

static int send_reg(uint8_t ac_id, uint8_t nei_id, int16_t sigma)
{
  size_t n = stub_frame_reg_table(frame, sizeof(frame), 0 /* ground */, ac_id, nei_id, sigma);
  return stub_datalink_receive(frame, n);
}

static int send_theta(uint8_t sender, float theta)
{
  size_t n = stub_frame_theta(frame, sizeof(frame), sender, AC_ID, theta);
  return stub_datalink_receive(frame, n);
}

static unsigned count(void)
{
  uint8_t n = 0;
  CHECK_EQ_INT(gvf_dcf_neighbor_count(&gvf_dcf_pprz_state, &n), GVF_DCF_STATUS_OK, "neighbor_count status");
  return n;
}

static struct gvf_dcf_neighbor_info slot(uint32_t i)
{
  struct gvf_dcf_neighbor_info info;
  CHECK_EQ_INT(gvf_dcf_neighbor_info_init(&info), GVF_DCF_STATUS_OK, "neighbor_info_init");
  CHECK_EQ_INT(gvf_dcf_get_neighbor(&gvf_dcf_pprz_state, i, stub_time_ms, &info), GVF_DCF_STATUS_OK,
               "get_neighbor status");
  return info;
}

static void test_encoder_vector(void)
{
  /* a known frame: DCF_THETA from aircraft 5 to aircraft 7 with theta = 1.0 */
  static const uint8_t expected[12] = {0x99, 0x0c, 0x05, 0x07, 0x01, 0xfe, 0x00, 0x00, 0x80, 0x3f, 0xd6, 0x00};
  size_t n = stub_frame_theta(frame, sizeof(frame), 5, 7, 1.0f);
  size_t i;
  CHECK_EQ_INT(n, sizeof(expected), "test vector length");
  for (i = 0; i < sizeof(expected) && i < n; i++) {
    CHECK_EQ_INT(frame[i], expected[i], "test vector byte");
  }
  CHECK_TRUE(pprz_v2_check(frame, n), "test vector checks");
  frame[7] ^= 0x01;
  CHECK_TRUE(!pprz_v2_check(frame, n), "a corrupted frame fails its checksum");
  CHECK_EQ_INT(stub_datalink_receive(frame, n), 0, "a corrupted frame is not dispatched");
}

static void test_reg_table(void)
{
  struct gvf_dcf_neighbor_info info;
  unsigned info_before;

  /* for another aircraft: ignored, silently */
  info_before = stub_info_count;
  CHECK_EQ_INT(send_reg(3, 1, 900), 1, "dispatched");
  CHECK_EQ_INT(count(), 0, "registration for aircraft 3 ignored");
  CHECK_EQ_INT(stub_info_count, info_before, "no INFO_MSG for another aircraft");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_registrations, 0, "not a refusal");

  /* for this aircraft: 900 deci-degrees = 90 degrees */
  CHECK_EQ_INT(send_reg(AC_ID, 1, 900), 1, "dispatched");
  CHECK_EQ_INT(count(), 1, "neighbour 1 registered");
  info = slot(0);
  CHECK_EQ_INT(info.id, 1, "slot 0 id");
  CHECK_NEAR(info.sigma_rad, PI_F / 2.f, 1e-5, "sigma 900 deci-degrees");
  CHECK_EQ_INT(info.has_phase, 0, "no phase yet");

  /* update of the same neighbour, negative angle (two's complement on the wire) */
  CHECK_EQ_INT(send_reg(AC_ID, 1, -450), 1, "dispatched");
  CHECK_EQ_INT(count(), 1, "update keeps one slot");
  CHECK_NEAR(slot(0).sigma_rad, -PI_F / 4.f, 1e-5, "sigma -450 deci-degrees");

  /* fill the table (DCF_MAX_NEIGHBORS = 4) */
  CHECK_EQ_INT(send_reg(AC_ID, 3, 1200), 1, "dispatched");
  CHECK_EQ_INT(send_reg(AC_ID, 4, -1800), 1, "dispatched");
  CHECK_EQ_INT(send_reg(AC_ID, 5, 32767), 1, "dispatched");
  CHECK_EQ_INT(count(), 4, "four neighbours");
  CHECK_EQ_INT(slot(1).id, 3, "slot 1 id");
  CHECK_NEAR(slot(1).sigma_rad, 2.f * PI_F / 3.f, 1e-5, "sigma 1200");
  CHECK_NEAR(fabsf(slot(2).sigma_rad), PI_F, 1e-5, "sigma -1800 is half a turn");
  /* 32767 deci-degrees = 3276.7 degrees = 9 turns + 36.7 degrees */
  CHECK_NEAR(slot(3).sigma_rad, 36.7f * PI_F / 180.f, 1e-3, "sigma 32767 wrapped");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_registrations, 0, "no refusal so far");

  /* full table: refused, reported, table unchanged */
  info_before = stub_info_count;
  CHECK_EQ_INT(send_reg(AC_ID, 6, 100), 1, "dispatched");
  CHECK_EQ_INT(count(), 4, "full table keeps four");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_registrations, 1, "refusal counted");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_TABLE_FULL, "refusal status");
  CHECK_EQ_INT(stub_info_count, info_before + 1, "INFO_MSG sent");
  CHECK_TRUE(strstr(stub_info_last, "GVF_DCF_STATUS_TABLE_FULL") != NULL, "INFO_MSG names the refusal");
  CHECK_TRUE(strstr(stub_info_last, "DCF_REG_TABLE") != NULL, "INFO_MSG names the message");

  /* an update of a registered neighbour still works on a full table */
  CHECK_EQ_INT(send_reg(AC_ID, 5, 0), 1, "dispatched");
  CHECK_NEAR(slot(3).sigma_rad, 0.f, 1e-6, "update on a full table");

  /* own id as a neighbour: refused */
  CHECK_EQ_INT(send_reg(AC_ID, AC_ID, 0), 1, "dispatched");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_registrations, 2, "own id refused");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_INVALID_ID, "own id status");
}

static void test_theta(void)
{
  struct gvf_dcf_neighbor_info info;
  unsigned info_before = stub_info_count;

  stub_time_ms = 1234;
  CHECK_EQ_INT(send_theta(3, 0.5f), 1, "dispatched");
  info = slot(1);
  CHECK_EQ_INT(info.id, 3, "slot 1 is neighbour 3");
  CHECK_EQ_INT(info.has_phase, 1, "phase stored");
  CHECK_NEAR(info.theta_rad, 0.5f, 0.f, "theta stored at full precision");
  CHECK_EQ_INT(info.age_ms, 0, "age at reception");
  stub_time_ms = 1300;
  CHECK_EQ_INT(slot(1).age_ms, 66, "age 66 ms later");
  CHECK_EQ_INT(slot(0).has_phase, 0, "neighbour 1 untouched");

  /* beyond pi: wrapped */
  CHECK_EQ_INT(send_theta(4, 4.0f), 1, "dispatched");
  CHECK_NEAR(slot(2).theta_rad, 4.0f - 2.f * PI_F, 1e-5, "theta wrapped");

  /* unknown sender: ignored and counted, no INFO_MSG */
  CHECK_EQ_INT(send_theta(9, 1.0f), 1, "dispatched");
  CHECK_EQ_INT(gvf_dcf_pprz.unknown_thetas, 1, "unknown sender counted");
  CHECK_EQ_INT(count(), 4, "unknown sender not registered");
  CHECK_EQ_INT(stub_info_count, info_before, "no INFO_MSG for an unknown sender");
}

static void test_dcf_telemetry(void)
{
  unsigned before = stub_dcf_count;
  int i;
  stub_time_ms = 2000;
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_DCF), "DCF registered");
  CHECK_EQ_INT(stub_dcf_count, before + 1, "one DCF message");
  CHECK_EQ_INT(stub_dcf_nb_table, 16, "table 4 x 4");
  CHECK_EQ_INT(stub_dcf_nb_errors, 4, "errors 4");
  /* slot 0: neighbour 1, sigma -45 degrees, no phase yet */
  CHECK_EQ_INT(stub_dcf_table[0], 1, "slot 0 id");
  CHECK_EQ_INT(stub_dcf_table[2], -450, "negative sigma stays negative");
  CHECK_EQ_INT(stub_dcf_table[3], INT16_MAX, "no phase: age saturates");
  /* slot 1: neighbour 3, theta 0.5 rad, sigma 120 degrees, phase at 1234 ms */
  CHECK_EQ_INT(stub_dcf_table[4], 3, "slot 1 id");
  CHECK_EQ_INT(stub_dcf_table[5], (int)lround(DECIDEG(0.5)), "theta in deci-degrees");
  CHECK_EQ_INT(stub_dcf_table[6], 1200, "sigma in deci-degrees");
  CHECK_EQ_INT(stub_dcf_table[7], 2000 - 1234, "age in ms");
  /* slot 2: neighbour 4, theta 4 - 2 pi (negative) */
  CHECK_EQ_INT(stub_dcf_table[9], (int)lround(DECIDEG(4.0 - 2.0 * 3.14159265358979)), "negative theta");
  CHECK_EQ_INT(stub_dcf_table[11], 2000 - 1300, "age of neighbour 4");
  for (i = 0; i < 4; i++) {
    CHECK_EQ_INT(stub_dcf_errors[i], 0, "no tick yet: no error");
  }

  /* age clamps to int16 after 32.767 s */
  stub_time_ms = 1234 + 40000;
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_DCF), "DCF registered");
  CHECK_EQ_INT(stub_dcf_table[7], INT16_MAX, "old phase: age saturates");
}

static void test_settings(void)
{
  struct gvf_dcf_config config;
  unsigned info_before = stub_info_count;

  CHECK_EQ_INT(gvf_dcf_config_default(&config), GVF_DCF_STATUS_OK, "config_default");
  /* radius 0: out of range */
  gvf_dcf_pprz_SetRadius(0.f);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 1, "radius 0 refused");
  CHECK_NEAR(dcf_control.radius, 80.f, 0.f, "radius kept");
  CHECK_EQ_INT(stub_info_count, info_before + 1, "refusal reported");
  CHECK_TRUE(strstr(stub_info_last, "radius") != NULL, "INFO_MSG names the setting");

  /* k = 7 with four neighbours: 80 - 7 pi 4 < 1 breaks confinement */
  gvf_dcf_pprz_SetK(7.f);
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 2, "k 7 refused");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_CONFINEMENT, "confinement status");
  CHECK_NEAR(dcf_control.k, 1.f, 0.f, "k kept");
  gvf_dcf_pprz_SetK(5.f);
  CHECK_NEAR(dcf_control.k, 5.f, 0.f, "k 5 accepted");

  /* radius 50 with k 5, N 4: 50 - 62.8 < 1 refused; 100 accepted */
  gvf_dcf_pprz_SetRadius(50.f);
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_CONFINEMENT, "small radius breaks confinement");
  CHECK_NEAR(dcf_control.radius, 80.f, 0.f, "radius kept");
  gvf_dcf_pprz_SetRadius(100.f);
  CHECK_NEAR(dcf_control.radius, 100.f, 0.f, "radius 100 accepted");

  /* direction: 0 refused, -1 accepted */
  gvf_dcf_pprz_SetS(0.f);
  CHECK_EQ_INT(dcf_control.s, 1, "s 0 refused");
  gvf_dcf_pprz_SetS(-1.f);
  CHECK_EQ_INT(dcf_control.s, -1, "s -1 accepted");

  gvf_dcf_pprz_SetKe(2.f);
  gvf_dcf_pprz_SetKn(0.5f);
  gvf_dcf_pprz_SetKe(-1.f);
  CHECK_NEAR(dcf_control.ke, 2.f, 0.f, "ke -1 refused, 2 kept");
  CHECK_NEAR(dcf_control.kn, 0.5f, 0.f, "kn 0.5 accepted");
  gvf_dcf_pprz_SetTimeout(2500.f);
  CHECK_EQ_INT(dcf_control.timeout, 2500, "timeout accepted");
  gvf_dcf_pprz_SetTimeout(-5.f);
  CHECK_EQ_INT(dcf_control.timeout, 2500, "negative timeout refused");
  gvf_dcf_pprz_SetBroadtime(500.f);
  CHECK_EQ_INT(dcf_control.broadtime, 500, "broadtime accepted");

  /* the library holds what the settings show */
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_NEAR(config.gain_k, 5.f, 0.f, "library k");
  CHECK_NEAR(config.radius_m, 100.f, 0.f, "library radius");
  CHECK_EQ_INT(config.direction, -1, "library s");
  CHECK_NEAR(config.gain_ke, 2.f, 0.f, "library ke");
  CHECK_NEAR(config.gain_kn, 0.5f, 0.f, "library kn");
  CHECK_EQ_INT(config.timeout_ms, 2500, "library timeout");
  CHECK_EQ_INT(config.max_neighbors, 4, "library max neighbours");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 6, "refusals counted");

  /* the settings are 16-bit (upstream's dcf_control): broadtime beyond 65535 ms is refused, a
   * library timeout beyond it (accepted up to GVF_DCF_MAX_TIMEOUT_MS) shows saturated */
  info_before = stub_info_count;
  gvf_dcf_pprz_SetBroadtime(65535.f);
  CHECK_EQ_INT(dcf_control.broadtime, 65535, "broadtime 65535 accepted");
  gvf_dcf_pprz_SetBroadtime(65536.f);
  CHECK_EQ_INT(dcf_control.broadtime, 65535, "broadtime 65536 refused");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 7, "broadtime refusal counted");
  CHECK_EQ_INT(gvf_dcf_pprz.last_refusal, GVF_DCF_STATUS_INVALID_CONFIG, "broadtime refusal status");
  CHECK_EQ_INT(stub_info_count, info_before + 1, "broadtime refusal reported");
  CHECK_TRUE(strstr(stub_info_last, "setting broadtime refused") != NULL, "INFO_MSG names broadtime");
  gvf_dcf_pprz_SetBroadtime(500.f);
  gvf_dcf_pprz_SetTimeout(70000.f);
  CHECK_EQ_INT(gvf_dcf_get_config(&gvf_dcf_pprz_state, &config), GVF_DCF_STATUS_OK, "get_config");
  CHECK_EQ_INT(config.timeout_ms, 70000, "library takes 70 s");
  CHECK_EQ_INT(dcf_control.timeout, UINT16_MAX, "the 16-bit setting saturates");
  gvf_dcf_pprz_SetTimeout(2500.f);
  CHECK_EQ_INT(dcf_control.timeout, 2500, "timeout back to 2500");
  CHECK_EQ_INT(gvf_dcf_pprz.refused_settings, 7, "no further refusal");
}

/* GVF telemetry is for while one of the module's flight-plan functions flies: this program never
 * calls one, so the registered GVF message stays silent */
static void test_gvf_silent(void)
{
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_GVF), "GVF registered");
  CHECK_EQ_INT(stub_gvf_count, 0, "no GVF message: the module has not flown");
  CHECK_EQ_INT(gvf_dcf_pprz.last_flown_ms, 0, "never flown");
}

static void test_clear(void)
{
  int i;
  CHECK_EQ_INT(send_reg(1, 0, 0), 1, "dispatched");
  CHECK_EQ_INT(count(), 4, "clear for another aircraft ignored");
  CHECK_EQ_INT(send_reg(AC_ID, 0, 0), 1, "dispatched");
  CHECK_EQ_INT(count(), 0, "table cleared");
  CHECK_TRUE(stub_telemetry_send(PPRZ_MSG_ID_DCF), "DCF registered");
  for (i = 0; i < 4; i++) {
    CHECK_EQ_INT(stub_dcf_table[4 * i], -1, "free slot id -1");
    CHECK_EQ_INT(stub_dcf_table[4 * i + 3], 0, "free slot age 0");
  }
  /* a phase from a former neighbour is now unknown */
  CHECK_EQ_INT(send_theta(3, 0.1f), 1, "dispatched");
  CHECK_EQ_INT(gvf_dcf_pprz.unknown_thetas, 2, "former neighbour unknown");
  /* registrations work again */
  CHECK_EQ_INT(send_reg(AC_ID, 7, 300), 1, "dispatched");
  CHECK_EQ_INT(count(), 1, "registered after clear");
}

int main(void)
{
  stub_time_ms = 1000;
  gvf_dcf_pprz_init();
  /* the state's own id is AC_ID: a clear for another aircraft is not addressed to it, one for AC_ID
   * is (through the library's calls only: the state's layout is the library's) */
  CHECK_EQ_INT(gvf_dcf_handle_reg_table(&gvf_dcf_pprz_state, AC_ID + 1, 0, 0), GVF_DCF_STATUS_NOT_ADDRESSED,
               "own id: another aircraft's table");
  CHECK_EQ_INT(gvf_dcf_handle_reg_table(&gvf_dcf_pprz_state, AC_ID, 0, 0), GVF_DCF_STATUS_OK, "own id");
  CHECK_NEAR(dcf_control.k, 1.f, 0.f, "k from -DDCF_GAIN_K");
  CHECK_NEAR(dcf_control.radius, 80.f, 0.f, "default radius");
  CHECK_EQ_INT(dcf_control.broadtime, 200, "default broadtime");
  CHECK_EQ_INT(dcf_control.timeout, 1500, "default timeout");
  CHECK_EQ_INT(dcf_control.s, 1, "default s");
  CHECK_EQ_INT(stub_info_count, 0, "init reports nothing");

  test_encoder_vector();
  test_reg_table();
  test_theta();
  test_dcf_telemetry();
  test_gvf_silent();
  test_settings();
  test_clear();
  return check_summary("test_datalink");
}
