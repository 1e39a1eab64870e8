/*
 * Host stub of Paparazzi's modules/datalink/downlink.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef DOWNLINK_H
#define DOWNLINK_H

#include "pprzlink/messages.h"

struct stub_transport {
  struct transport_tx trans_tx;
};
struct stub_link {
  struct link_device device;
};

extern struct stub_transport stub_tp;
extern struct stub_link stub_uart;

#define DefaultChannel stub_tp
#define DefaultDevice stub_uart

#endif
