<!DOCTYPE airframe SYSTEM "../airframe.dtd">
<!--
  Example steering rover (kinematic bicycle: front-wheel steering, drive-shaft distance 0.25 m, steering
  limit 15 deg) flying the gvf_dcf distributed circular formation. Paparazzi's rover_steering autopilot
  steers, in its NAV mode (this airframe's AUTO2), by the turn rate the module hands to gvf_common.
  Apogee (STM32F4, ChibiOS, softfp) for the real rover, NPS with Paparazzi's fdm_rover for simulation.
  Same file on Paparazzi before and after the 2025 GVF refactor: it loads gvf_common, not a GVF module.

  The formation's gains: r = 8 m, k = 0.5 m/rad. The confinement bound asks r - pi k N >= 1 m for the
  largest neighbour count N: 8 - 0.5 pi 2 = 4.86 m on the example path of three rovers (N = 2; the middle
  rover has two neighbours), so every commanded circle is at least 4.9 m and at most 11.1 m. The smallest
  turn the rover can make is L / tan(15 deg) = 0.93 m, well inside. A gain of 1 on a 5 m circle (the
  paper's lab rover test) gives 5 - 2 pi = -1.3 m: the library refuses it (CONFINEMENT).
  SPDX-License-Identifier: MIT OR Apache-2.0
-->
<airframe name="gvf_dcf_rover">
  <description>Steering rover with the gvf_dcf distributed circular formation (Rust library)</description>

  <firmware name="rover">
    <autopilot name="rover_steering.xml"/>

    <target name="ap" board="apogee_1.0_chibios">
      <module name="radio_control" type="sbus"/>
    </target>
    <target name="nps" board="pc">
      <module name="radio_control" type="ppm"/>
      <!-- Paparazzi's kinematic bicycle model -->
      <module name="fdm" type="rover"/>
      <define name="NPS_BYPASS_AHRS" value="TRUE"/>
      <define name="NPS_BYPASS_INS" value="TRUE"/>
      <!-- NPS steps its fdm every 1 / SYS_TIME_FREQUENCY s, and fdm_rover integrates each step over a fixed
           1 ms (nps_fdm_rover.c: curr_dt = 0.001): at the default 2 x PERIODIC_FREQUENCY = 200 Hz the
           simulated rover would cover a fifth of the speed it reports. 1 kHz makes the two agree. -->
      <define name="SYS_TIME_FREQUENCY" value="1000"/>
    </target>

    <configure name="PERIODIC_FREQUENCY" value="100"/>
    <configure name="NAVIGATION_FREQUENCY" value="20"/>

    <module name="actuators" type="pwm"/>
    <module name="telemetry" type="xbee_api"/>
    <module name="imu" type="apogee"/>
    <module name="gps" type="ublox"/>
    <module name="ahrs" type="float_dcm">
      <define name="AHRS_FLOAT_MIN_SPEED_GPS_COURSE" value="0.1"/>
    </module>
    <module name="ins"/>
    <module name="nav" type="rover_base"/>
    <module name="guidance" type="rover_steering">
      <define name="MAX_DELTA" value="15.0"/>
      <define name="DRIVE_SHAFT_DISTANCE" value="0.25"/>
      <define name="SR_MEASURED_KF" value="1400.0"/>
      <define name="MIN_CMD_SHUT" value="3800"/>
      <define name="MAX_CMD_SHUT" value="1350"/>
    </module>

    <!-- the rover's steering reads the turn rate from gvf_common (no GVF module is needed) -->
    <module name="gvf_common"/>
    <module name="gvf_dcf"/>
  </firmware>

  <servos>
    <servo name="MOTOR_THROTTLE" no="1" min="1000" neutral="1500" max="2000"/>
    <servo name="MOTOR_STEERING" no="2" min="1000" neutral="1500" max="2000"/>
  </servos>

  <commands>
    <axis name="THROTTLE" failsafe_value="0"/>
    <axis name="STEERING" failsafe_value="0"/>
  </commands>

  <rc_commands>
    <set command="THROTTLE" value="@THROTTLE"/>
    <set command="STEERING" value="@ROLL"/>
  </rc_commands>

  <command_laws>
    <set servo="MOTOR_THROTTLE" value="@THROTTLE"/>
    <set servo="MOTOR_STEERING" value="@STEERING"/>
  </command_laws>

  <!-- r = 8 m, k = 0.5 m/rad (see above), clockwise; ke and kn as the paper's -->
  <section name="DCF" prefix="DCF_">
    <define name="MAX_NEIGHBORS" value="2"/>
    <define name="RADIUS" value="8." unit="m"/>
    <define name="GAIN_K" value="0.5" unit="m/rad"/>
    <define name="KE" value="1."/>
    <define name="KN" value="1."/>
    <define name="S" value="1"/>
    <define name="TIMEOUT" value="1500" unit="ms"/>
    <define name="BROADTIME" value="200" unit="ms"/>
  </section>

  <section name="AUTOPILOT">
    <define name="MODE_MANUAL" value="AP_MODE_DIRECT"/>
    <define name="MODE_AUTO1" value="AP_MODE_CRUISER"/>
    <define name="MODE_AUTO2" value="AP_MODE_NAV"/>
  </section>

  <section name="IMU" prefix="IMU_">
    <define name="BODY_TO_IMU_PHI" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_THETA" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_PSI" value="0." unit="deg"/>
  </section>

  <section name="AHRS" prefix="AHRS_">
    <!-- local magnetic field, unit vector (north, east, down) -->
    <define name="H_X" value="0.51"/>
    <define name="H_Y" value="0.0"/>
    <define name="H_Z" value="0.86"/>
    <define name="USE_GPS" value="TRUE"/>
  </section>

  <section name="BAT">
    <define name="CATASTROPHIC_BAT_LEVEL" value="6.5" unit="V"/>
    <define name="CRITIC_BAT_LEVEL" value="6.8" unit="V"/>
    <define name="LOW_BAT_LEVEL" value="7.0" unit="V"/>
    <define name="MAX_BAT_LEVEL" value="8.4" unit="V"/>
  </section>

  <section name="SIMULATOR" prefix="NPS_">
    <define name="SENSORS_PARAMS" value="nps_sensors_params_default.h" type="string"/>
  </section>

  <section name="GCS">
    <define name="AC_ICON" value="rover"/>
  </section>
</airframe>
