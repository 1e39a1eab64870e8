<!DOCTYPE airframe SYSTEM "../airframe.dtd">
<!--
  The example airframe (gvf_dcf_apogee.xml), NPS only, with a C module that calls the C math library
  besides gvf_dcf: digital_cam_gpio, a camera on a GPIO, whose common part (digital_cam_common, dc.c)
  calls fmodf. The Rust archive carries its own copies of some C math functions; this aircraft
  checks that the C code still links glibc's (scripts/paparazzi-check, DCF_NPS_LIBM).
  SPDX-License-Identifier: MIT OR Apache-2.0
-->
<airframe name="gvf_dcf_nps_libm">
  <description>Fixed-wing with the gvf_dcf distributed circular formation (Rust library) and a digital camera module (NPS)</description>

  <firmware name="fixedwing">
    <target name="nps" board="pc">
      <module name="fdm" type="fixedwing_sim"/>
      <module name="radio_control" type="ppm"/>
    </target>

    <configure name="NAVIGATION_FREQUENCY" value="20"/>

    <module name="telemetry" type="xbee_api"/>
    <module name="imu" type="apogee">
      <!-- the Apogee's sensor axes as mounted in this example -->
      <define name="IMU_APOGEE_CHAN_X" value="1"/>
      <define name="IMU_APOGEE_CHAN_Y" value="0"/>
    </module>
    <module name="ahrs" type="float_dcm"/>
    <module name="ins" type="alt_float"/>
    <module name="gps" type="ublox"/>
    <module name="control" type="new"/>
    <module name="navigation"/>
    <module name="tlsf"/>

    <!-- the crate is looked for at $(PAPARAZZI_HOME)/sw/ext/gvf_dcf; elsewhere, add
         <configure name="GVF_DCF_CRATE_DIR" value="/path/to/gvf_dcf"/> here or pass it to make -->
    <module name="gvf_dcf"/>
    <!-- a C libm user: a camera on a GPIO; its common part, dc.c, calls fmodf -->
    <module name="digital_cam_gpio">
      <define name="DC_SHUTTER_GPIO" value="GPIOC,GPIO12"/>
    </module>
  </firmware>

  <servos>
    <servo name="MOTOR" no="0" min="1000" neutral="1000" max="2000"/>
    <servo name="AILEVON_LEFT" no="1" min="1100" neutral="1500" max="1900"/>
    <servo name="AILEVON_RIGHT" no="2" min="1900" neutral="1500" max="1100"/>
  </servos>

  <commands>
    <axis name="THROTTLE" failsafe_value="0"/>
    <axis name="ROLL" failsafe_value="0"/>
    <axis name="PITCH" failsafe_value="0"/>
  </commands>

  <rc_commands>
    <set command="THROTTLE" value="@THROTTLE"/>
    <set command="ROLL" value="@ROLL"/>
    <set command="PITCH" value="@PITCH"/>
  </rc_commands>

  <section name="MIXER">
    <define name="AILEVON_AILERON_RATE" value="0.75"/>
    <define name="AILEVON_ELEVATOR_RATE" value="0.75"/>
  </section>

  <command_laws>
    <let var="aileron" value="@ROLL  * AILEVON_AILERON_RATE"/>
    <let var="elevator" value="@PITCH * AILEVON_ELEVATOR_RATE"/>
    <set servo="MOTOR" value="@THROTTLE"/>
    <set servo="AILEVON_LEFT" value="$elevator + $aileron"/>
    <set servo="AILEVON_RIGHT" value="$elevator - $aileron"/>
  </command_laws>

  <!-- The paper's flight: r = 80 m, k = 10, ke = kn = 1, clockwise -->
  <section name="DCF" prefix="DCF_">
    <define name="MAX_NEIGHBORS" value="4"/>
    <define name="RADIUS" value="80." unit="m"/>
    <define name="GAIN_K" value="10." unit="m/rad"/>
    <define name="KE" value="1."/>
    <define name="KN" value="1."/>
    <define name="S" value="1"/>
    <define name="TIMEOUT" value="1500" unit="ms"/>
    <define name="BROADTIME" value="200" unit="ms"/>
  </section>

  <section name="MISC">
    <define name="NOMINAL_AIRSPEED" value="13." unit="m/s"/>
    <define name="CARROT" value="5." unit="s"/>
    <define name="DEFAULT_CIRCLE_RADIUS" value="80."/>
  </section>

  <section name="AUTO1" prefix="AUTO1_">
    <define name="MAX_ROLL" value="45" unit="deg"/>
    <define name="MAX_PITCH" value="30" unit="deg"/>
  </section>

  <section name="IMU" prefix="IMU_">
    <!-- NPS simulates an ideal magnetometer -->
    <define name="MAG_X_NEUTRAL" value="0"/>
    <define name="MAG_Y_NEUTRAL" value="0"/>
    <define name="MAG_Z_NEUTRAL" value="0"/>
    <define name="BODY_TO_IMU_PHI" value="0" unit="deg"/>
    <define name="BODY_TO_IMU_THETA" value="-2" unit="deg"/>
    <define name="BODY_TO_IMU_PSI" value="0" unit="deg"/>
  </section>

  <section name="INS" prefix="INS_">
    <!-- local magnetic field, unit vector (north, east, down) -->
    <define name="H_X" value="0.51"/>
    <define name="H_Y" value="0.0"/>
    <define name="H_Z" value="0.86"/>
  </section>

  <section name="BAT">
    <define name="CATASTROPHIC_BAT_LEVEL" value="9.3" unit="V"/>
    <define name="CRITIC_BAT_LEVEL" value="9.6" unit="V"/>
    <define name="LOW_BAT_LEVEL" value="10.1" unit="V"/>
    <define name="MAX_BAT_LEVEL" value="12.4" unit="V"/>
  </section>

  <section name="HORIZONTAL CONTROL" prefix="H_CTL_">
    <!-- the roll limit that bounds the formation's roll set point -->
    <define name="ROLL_MAX_SETPOINT" value="35" unit="deg"/>
    <define name="ROLL_ATTITUDE_GAIN" value="7500."/>
    <define name="ROLL_RATE_GAIN" value="300."/>
    <define name="ROLL_IGAIN" value="100."/>
    <define name="COURSE_PGAIN" value="0.8"/>
    <define name="PITCH_MAX_SETPOINT" value="25." unit="deg"/>
    <define name="PITCH_MIN_SETPOINT" value="-25." unit="deg"/>
    <define name="PITCH_PGAIN" value="15000."/>
    <define name="PITCH_DGAIN" value="400."/>
    <define name="PITCH_IGAIN" value="300."/>
    <define name="PITCH_OF_ROLL" value="1." unit="deg"/>
    <define name="AILERON_OF_THROTTLE" value="0."/>
    <define name="ELEVATOR_OF_ROLL" value="0."/>
  </section>

  <section name="VERTICAL CONTROL" prefix="V_CTL_">
    <define name="POWER_CTL_BAT_NOMINAL" value="11.1" unit="volt"/>
    <define name="ALTITUDE_PGAIN" value="0.12"/>
    <define name="ALTITUDE_MAX_CLIMB" value="3."/>
    <define name="AUTO_CLIMB_LIMIT" value="2*V_CTL_ALTITUDE_MAX_CLIMB"/>
    <define name="AUTO_THROTTLE_NOMINAL_CRUISE_THROTTLE" value="0.45"/>
    <define name="AUTO_THROTTLE_MIN_CRUISE_THROTTLE" value="0.25"/>
    <define name="AUTO_THROTTLE_MAX_CRUISE_THROTTLE" value="0.85"/>
    <define name="AUTO_THROTTLE_CLIMB_THROTTLE_INCREMENT" value="0.15" unit="%/(m/s)"/>
    <define name="AUTO_THROTTLE_PGAIN" value="0.012"/>
    <define name="AUTO_THROTTLE_DGAIN" value="0.002"/>
    <define name="AUTO_THROTTLE_IGAIN" value="0.01"/>
    <define name="AUTO_THROTTLE_PITCH_OF_VZ_PGAIN" value="0.1"/>
    <define name="AUTO_PITCH_PGAIN" value="0.03"/>
    <define name="AUTO_PITCH_DGAIN" value="0.01"/>
    <define name="AUTO_PITCH_IGAIN" value="0."/>
    <define name="AUTO_PITCH_MAX_PITCH" value="20" unit="deg"/>
    <define name="AUTO_PITCH_MIN_PITCH" value="-20" unit="deg"/>
    <define name="PITCH_TRIM" value="0." unit="deg"/>
    <define name="THROTTLE_SLEW" value="0.1"/>
  </section>

  <section name="FAILSAFE" prefix="FAILSAFE_">
    <define name="DELAY_WITHOUT_GPS" value="2" unit="s"/>
    <define name="DEFAULT_THROTTLE" value="0.3" unit="%"/>
    <define name="DEFAULT_ROLL" value="0.3" unit="rad"/>
    <define name="DEFAULT_PITCH" value="0.5" unit="rad"/>
    <define name="HOME_RADIUS" value="100" unit="m"/>
  </section>

  <section name="SIMULATOR" prefix="NPS_">
    <define name="SENSORS_PARAMS" value="nps_sensors_params_default.h" type="string"/>
  </section>
</airframe>
