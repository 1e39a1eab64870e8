/*
 * Host stub of Paparazzi's pprzlink/pprzlink_device.h for the gvf_dcf glue tests.
 * Declares only what the glue uses, with Paparazzi's signatures, as a Paparazzi tree declares them.
 * SPDX-License-Identifier: MIT OR Apache-2.0
 */
#ifndef PPRZLINK_DEVICE_H
#define PPRZLINK_DEVICE_H

/* opaque here: the stubs only need its address */
struct link_device {
  void *periph;
};

#endif
