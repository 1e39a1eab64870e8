/*
 * Host stub of Paparazzi's pprzlink/messages.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZLINK_MESSAGES_H
#define PPRZLINK_MESSAGES_H

#include <stdint.h>
#include <string.h>
#include "pprzlink/pprzlink_transport.h"

/* telemetry class ids (messages.xml) */
#define PPRZ_MSG_ID_DCF 40
#define PPRZ_MSG_ID_GVF 71
#define PPRZ_MSG_ID_INFO_MSG 215
#define PPRZ_MSG_ID_DCF_THETA 254
/* datalink class */
#define PPRZ_MSG_ID_DCF_REG_TABLE 158

/* generated senders (one pointer per scalar field, a length and a pointer per array) */
extern void pprz_msg_send_DCF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                              uint8_t nb_table, int16_t *_table, uint8_t nb_errors, int16_t *_errors);
extern void pprz_msg_send_INFO_MSG(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                                   uint8_t nb_msg, char *_msg);
/* pprzlink v2 API: the receiver is msg->receiver_id */
extern void pprzlink_msg_send_DCF_THETA(struct pprzlink_msg *msg, float *_theta);

/* GVF: 5 fields (error, traj, s, ke, p) up to pprzlink 2025-05, 10 since (error_n, n_norm, t_norm,
 * omega_d, omega added). The tests build each program against both: -DSTUB_PPRZLINK_GVF_FIELDS=5 or
 * 10 (default). The newer generated header is the one with the DL_GVF_omega_d getter. */
#ifndef STUB_PPRZLINK_GVF_FIELDS
#define STUB_PPRZLINK_GVF_FIELDS 10
#endif

#if STUB_PPRZLINK_GVF_FIELDS == 10
/* the getter (buf at SENDER): error, traj, s, ke, then p (length byte and floats), error_n, n_norm,
 * t_norm, omega_d, omega */
static inline float pprzlink_get_DL_GVF_omega_d(uint8_t *_payload)
{
  unsigned offset = 4u + 4u + 1u + 1u + 4u;
  uint32_t bits;
  float value;
  offset += 1u + 4u * _payload[offset] + 3u * 4u;
  bits = (uint32_t)_payload[offset] | ((uint32_t)_payload[offset + 1] << 8) |
         ((uint32_t)_payload[offset + 2] << 16) | ((uint32_t)_payload[offset + 3] << 24);
  memcpy(&value, &bits, sizeof(value));
  return value;
}
#define DL_GVF_omega_d(_payload) pprzlink_get_DL_GVF_omega_d((uint8_t *)(_payload))

extern void pprz_msg_send_GVF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                              float *_error, uint8_t *_traj, int8_t *_s, float *_ke, uint8_t nb_p,
                              float *_p, float *_error_n, float *_n_norm, float *_t_norm,
                              float *_omega_d, float *_omega);
#elif STUB_PPRZLINK_GVF_FIELDS == 5
extern void pprz_msg_send_GVF(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                              float *_error, uint8_t *_traj, int8_t *_s, float *_ke, uint8_t nb_p,
                              float *_p);
#else
#error "STUB_PPRZLINK_GVF_FIELDS is 5 (pprzlink up to 2025-05) or 10 (pprzlink 2025)"
#endif

#endif
