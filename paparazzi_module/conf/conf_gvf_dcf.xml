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
  <!-- five more with the same flight plan: formations of up to 8 aircraft in NPS (scripts/paparazzi-flight) -->
  <aircraft
   name="DCF_NPS_24"
   ac_id="24"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="yellow"
  />
  <aircraft
   name="DCF_NPS_25"
   ac_id="25"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="cyan"
  />
  <aircraft
   name="DCF_NPS_26"
   ac_id="26"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="magenta"
  />
  <aircraft
   name="DCF_NPS_27"
   ac_id="27"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="brown"
  />
  <aircraft
   name="DCF_NPS_28"
   ac_id="28"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="grey"
  />
  <!-- with Paparazzi's GVF module loaded too (its standby ellipse; the formation follows its direction and
       gains), on Paparazzi before the 2025 GVF refactor (gvf_module); DCF_NPS_GVF_CLASSIC below is the
       same on today's Paparazzi (gvf_classic). Build the one your tree has. -->
  <aircraft
   name="DCF_NPS_GVF"
   ac_id="34"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation_gvf_module.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml modules/gvf_module.xml~GVF~"
   gui_color="yellow"
  />
  <!-- with gvf_classic, Paparazzi since the 2025 GVF refactor: the roll flies through gvf_common (its
       k_roll) and the GVF tab is gvf_classic's -->
  <aircraft
   name="DCF_NPS_GVF_CLASSIC"
   ac_id="35"
   airframe="airframes/gvf_dcf/gvf_dcf_apogee.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation_gvf_classic.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml modules/gvf_classic.xml~GVF~"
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
  <!-- three steering rovers (nps target: fdm_rover; each with its own uplink port,
       make AIRCRAFT=DCF_ROVER_41 MODEM_PORT_IN=4341 nps.compile), the same on every Paparazzi -->
  <aircraft
   name="DCF_ROVER_41"
   ac_id="41"
   airframe="airframes/gvf_dcf/gvf_dcf_rover.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_rover.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_rover.xml"
   settings="settings/rover_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_rover_steering.xml~SR Guidance~ modules/imu_common.xml modules/nav_rover_base.xml modules/gvf_dcf.xml"
   gui_color="blue"
  />
  <aircraft
   name="DCF_ROVER_42"
   ac_id="42"
   airframe="airframes/gvf_dcf/gvf_dcf_rover.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_rover.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_rover.xml"
   settings="settings/rover_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_rover_steering.xml~SR Guidance~ modules/imu_common.xml modules/nav_rover_base.xml modules/gvf_dcf.xml"
   gui_color="orange"
  />
  <aircraft
   name="DCF_ROVER_43"
   ac_id="43"
   airframe="airframes/gvf_dcf/gvf_dcf_rover.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_rover.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_rover.xml"
   settings="settings/rover_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_rover_steering.xml~SR Guidance~ modules/imu_common.xml modules/nav_rover_base.xml modules/gvf_dcf.xml"
   gui_color="green"
  />
  <!-- real rover firmware, target ap: Apogee 1.0 (ChibiOS, softfp) -->
  <aircraft
   name="DCF_ROVER_AP"
   ac_id="44"
   airframe="airframes/gvf_dcf/gvf_dcf_rover.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_rover.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_rover.xml"
   settings="settings/rover_basic.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_rover_steering.xml~SR Guidance~ modules/imu_common.xml modules/nav_rover_base.xml modules/gvf_dcf.xml"
   gui_color="red"
  />
  <!-- NPS, with a C module that calls the C math library (digital_cam_gpio: dc.c calls fmodf) besides gvf_dcf -->
  <aircraft
   name="DCF_NPS_LIBM"
   ac_id="36"
   airframe="airframes/gvf_dcf/gvf_dcf_nps_libm.xml"
   radio="radios/cockpitSX.xml"
   telemetry="telemetry/gvf_dcf/gvf_dcf_fixedwing.xml"
   flight_plan="flight_plans/gvf_dcf/dcf_formation.xml"
   settings="settings/fixedwing_basic.xml settings/nps.xml"
   settings_modules="modules/ahrs_float_dcm.xml modules/electrical.xml modules/gps.xml modules/gps_ublox.xml modules/guidance_full_pid_fw.xml modules/imu_common.xml modules/nav_basic_fw.xml modules/stabilization_adaptive_fw.xml modules/gvf_dcf.xml"
   gui_color="white"
  />
</conf>
