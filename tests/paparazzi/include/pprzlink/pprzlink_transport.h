/*
 * Host stub of Paparazzi's pprzlink/pprzlink_transport.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZLINK_TRANSPORT_H
#define PPRZLINK_TRANSPORT_H

#include <stdint.h>
#include "pprzlink/pprzlink_device.h"

struct transport_tx {
  void *impl;
};

/* pprzlink v2 message header: who sends, to whom */
struct pprzlink_msg {
  struct transport_tx *trans;
  struct link_device *dev;
  uint8_t sender_id;
  uint8_t receiver_id;
  uint8_t component_id;
};

#endif
