<!--
  conf.xml for the gvf_dcf examples: copy to $PAPARAZZI_HOME/conf/conf.xml, or merge these entries into
  yours (AC_IDs must be unique in a conf.xml). Paths are relative to conf/. Installed out of tree
  (PAPARAZZI_MODULES_PATH), replace "modules/gvf_dcf.xml" in settings_modules by the module file's full
  path, $PAPARAZZI_MODULES_PATH/modules/gvf_dcf/gvf_dcf.xml: Paparazzi matches settings_modules
  entries against the path it loaded the module from. SPDX-License-Identifier: MIT OR Apache-2.0
-->
<conf>
  <!-- the paper's first aircraft (nps target: fdm_fixedwing_sim) -->
  <aircraft
   name="DCF_NPS_21"
   ac_id="21"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="blue"
  />
  <!-- the second (build each with its own uplink port: make AIRCRAFT=DCF_NPS_22 MODEM_PORT_IN=4322 nps.compile) -->
  <aircraft
   name="DCF_NPS_22"
   ac_id="22"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="orange"
  />
  <!-- the third -->
  <aircraft
   name="DCF_NPS_23"
   ac_id="23"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="green"
  />
  <!-- with Paparazzi's GVF module loaded too (its standby ellipse; the formation follows its direction and gains) -->
  <aircraft
   name="DCF_NPS_GVF"
   ac_id="24"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation_gvf_module.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml modules/gvf_module.xml~GVF~"
   gui_color="yellow"
  />
  <!-- real firmware, target ap: Apogee 1.0 (ChibiOS, softfp) -->
  <aircraft
   name="DCF_APOGEE"
   ac_id="31"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="red"
  />
  <!-- real firmware, target ap: Lisa/MX 2.1 (ChibiOS, hard float) -->
  <aircraft
   name="DCF_LISA_MX"
   ac_id="32"
   airframe="airframes/gvf_dcf/gvf_dcf_lisa_mx.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="purple"
  />
</conf>
