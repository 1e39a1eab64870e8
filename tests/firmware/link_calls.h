/* The functions of the library that the Paparazzi glue (the C files of paparazzi_module/modules/gvf_dcf/)
 * calls, as X-macro lists, for the link-size images link_circle and link_glue: their Rust .text is what
 * a firmware links. scripts/firmware-test fails when the two lists together differ from the calls it
 * finds in the glue.
 *   GVF_DCF_CIRCLE_FORMATION_CALLS: what upstream's DCF module does (distributed_circular, the
 *     datalink handlers, the settings, the DCF and GVF telemetry, init);
 *   GVF_DCF_ELLIPSE_AND_STANDBY_CALLS: distributed_elliptical, the standby orbits
 *     (gvf_dcf_circle_wp, gvf_dcf_ellipse_wp) and the wind (DCF_WIND_SOURCE: the wind tick, the
 *     on-board estimate).
 * SPDX-License-Identifier: MIT OR Apache-2.0 */
#ifndef GVF_DCF_LINK_CALLS_H
#define GVF_DCF_LINK_CALLS_H

#define GVF_DCF_CIRCLE_FORMATION_CALLS(X) \
  X(gvf_dcf_config_default)               \
  X(gvf_dcf_get_config)                   \
  X(gvf_dcf_get_neighbor)                 \
  X(gvf_dcf_get_shape)                    \
  X(gvf_dcf_gvf_output_init)              \
  X(gvf_dcf_handle_reg_table)             \
  X(gvf_dcf_init)                         \
  X(gvf_dcf_neighbor_info_init)           \
  X(gvf_dcf_get_link)                     \
  X(gvf_dcf_receive_phase_gated)          \
  X(gvf_dcf_set_config)                   \
  X(gvf_dcf_set_link)                     \
  X(gvf_dcf_status_name)                  \
  X(gvf_dcf_step)                         \
  X(gvf_dcf_tick_input_init)              \
  X(gvf_dcf_tick_output_init)

#define GVF_DCF_ELLIPSE_AND_STANDBY_CALLS(X) \
  X(gvf_dcf_ellipse_init)                    \
  X(gvf_dcf_gvf_circle)                      \
  X(gvf_dcf_gvf_ellipse)                     \
  X(gvf_dcf_gvf_params_default)              \
  X(gvf_dcf_set_circle)                      \
  X(gvf_dcf_set_ellipse)                     \
  X(gvf_dcf_step_ellipse)                    \
  X(gvf_dcf_get_wind)                        \
  X(gvf_dcf_get_wind_center)                 \
  X(gvf_dcf_set_wind)                        \
  X(gvf_dcf_set_wind_bound)                  \
  X(gvf_dcf_step_wind)                       \
  X(gvf_dcf_wind_estimator_get)              \
  X(gvf_dcf_wind_estimator_init)             \
  X(gvf_dcf_wind_estimator_update)           \
  X(gvf_dcf_wind_init)

#endif
