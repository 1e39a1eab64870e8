/*
 * Copyright (C) 2025 The gvf_dcf authors
 * SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * Licensed under either of the MIT licence or the Apache Licence 2.0, at your option. Both are
 * compatible with Paparazzi's GPL: this file may be built and distributed as part of Paparazzi.
 */

/**
 * @file modules/gvf_dcf/gvf_dcf_datalink.c
 *
 * The gvf_dcf module's datalink (see gvf_dcf_datalink.h): the fields of a received message are read
 * with pprzlink's generated DL_<MESSAGE>_<field>(buf) getters and handed to the library, which keeps
 * the neighbour table.
 */

#include "gvf_dcf_datalink.h"
#include "gvf_dcf_pprz.h"

#include <string.h>

#include "generated/airframe.h"
#include "state.h"
#include "mcu_periph/sys_time.h"
#include "modules/datalink/downlink.h"
#include "pprzlink/dl_protocol.h"

void gvf_dcf_pprz_parse_reg_table(uint8_t *buf)
{
  uint8_t ac_id = DL_DCF_REG_TABLE_ac_id(buf);
  uint8_t nei_id = DL_DCF_REG_TABLE_nei_id(buf);
  int16_t sigma = DL_DCF_REG_TABLE_desired_sigma(buf);
  gvf_dcf_status status = gvf_dcf_handle_reg_table(&gvf_dcf_pprz_state, ac_id, nei_id, sigma);

  if (status == GVF_DCF_STATUS_NOT_ADDRESSED) {
    return;
  }
  if (status != GVF_DCF_STATUS_OK) {
    gvf_dcf_pprz.refused_registrations++;
    gvf_dcf_pprz_report_refusal("DCF_REG_TABLE", status);
    return;
  }
  if (nei_id == 0) {
    /* table cleared: forget the errors of the slots that went away */
    memset(gvf_dcf_pprz_last.neighbor_error_rad, 0, sizeof(gvf_dcf_pprz_last.neighbor_error_rad));
  }
}

void gvf_dcf_pprz_parse_theta(uint8_t *buf)
{
  uint8_t sender = SenderIdOfPprzMsg(buf);
  float theta = DL_DCF_THETA_theta(buf);
  /* the gate predicts at the ground speed (the library takes the wind phase's rate while a wind is set) */
  float speed = stateGetHorizontalSpeedNorm_f();
  gvf_dcf_status status =
      gvf_dcf_receive_phase_gated(&gvf_dcf_pprz_state, sender, theta, get_sys_time_msec(), speed);
  if (status == GVF_DCF_STATUS_UNKNOWN_NEIGHBOR) {
    gvf_dcf_pprz.unknown_thetas++;
  } else if (status == GVF_DCF_STATUS_PHASE_GATED) {
    gvf_dcf_pprz.gated_thetas++;
  }
}

/* pprzlink v2: receiver = neighbour id */
void gvf_dcf_pprz_broadcast_theta(float theta, uint32_t now_ms)
{
  uint32_t i;
  for (i = 0; i < GVF_DCF_MAX_NEIGHBORS; i++) {
    struct gvf_dcf_neighbor_info info;
    struct pprzlink_msg msg;
    gvf_dcf_neighbor_info_init(&info);
    if (gvf_dcf_get_neighbor(&gvf_dcf_pprz_state, i, now_ms, &info) != GVF_DCF_STATUS_OK) {
      continue;
    }
    msg.trans = &(DefaultChannel).trans_tx;
    msg.dev = &(DefaultDevice).device;
    msg.sender_id = AC_ID;
    msg.receiver_id = info.id;
    msg.component_id = 0;
    pprzlink_msg_send_DCF_THETA(&msg, &theta);
  }
}
