/*
 * Host stub of Paparazzi's modules/datalink/telemetry.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef TELEMETRY_H
#define TELEMETRY_H

#include "std.h"
#include "pprzlink/pprzlink_transport.h"

typedef void (*telemetry_cb)(struct transport_tx *trans, struct link_device *dev);

struct periodic_telemetry {
  uint8_t nb;
};

extern struct periodic_telemetry stub_periodic_telemetry;
#define DefaultPeriodic (&stub_periodic_telemetry)

extern bool register_periodic_telemetry(struct periodic_telemetry *_pt, uint16_t _id, telemetry_cb _cb);

#endif
