/* Stub of Paparazzi's modules/datalink/telemetry.h and of the pprzlink declarations dcf.c reads
 * through it, for scripts/upstream-bench. A datalink buffer is a struct stub_dl_msg (the harness
 * fills one per message) instead of a pprzlink frame; sending DCF_THETA is counted, not encoded.
 * It ends with generated/modules.h: dcf.c uses gvf_control and the GVF ellipse without including
 * their header, which a Paparazzi build's generated headers bring.
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef TELEMETRY_H
#define TELEMETRY_H

#include <stdint.h>

#include "std.h"
#include "generated/airframe.h"

struct transport_tx { int unused; };
struct link_device { int unused; };
struct pprzlink_msg {
  struct transport_tx *trans;
  struct link_device *dev;
  uint8_t sender_id;
  uint8_t receiver_id;
  uint8_t component_id;
};
struct stub_channel { struct transport_tx trans_tx; };
struct stub_device { struct link_device device; };
extern struct stub_channel stub_default_channel;
extern struct stub_device stub_default_device;
#define DefaultChannel stub_default_channel
#define DefaultDevice stub_default_device

/* one received message: DCF_REG_TABLE (ac_id, nei_id, desired_sigma) or DCF_THETA (theta) */
struct stub_dl_msg {
  uint8_t sender_id;
  uint8_t ac_id;
  uint8_t nei_id;
  int16_t desired_sigma; /* [0.1 deg] */
  float theta;           /* [rad] */
};
#define STUB_DL(_buf) ((const struct stub_dl_msg *)(const void *)(_buf))
#define SenderIdOfPprzMsg(_buf) (STUB_DL(_buf)->sender_id)
#define DL_DCF_REG_TABLE_ac_id(_buf) (STUB_DL(_buf)->ac_id)
#define DL_DCF_REG_TABLE_nei_id(_buf) (STUB_DL(_buf)->nei_id)
#define DL_DCF_REG_TABLE_desired_sigma(_buf) (STUB_DL(_buf)->desired_sigma)
#define DL_DCF_THETA_theta(_buf) (STUB_DL(_buf)->theta)

extern void pprzlink_msg_send_DCF_THETA(struct pprzlink_msg *msg, float *theta);

#include "generated/modules.h"

#endif
