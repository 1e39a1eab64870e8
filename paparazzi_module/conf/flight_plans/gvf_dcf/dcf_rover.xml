<!DOCTYPE flight_plan SYSTEM "../flight_plan.dtd">
<!--
  Example flight plan of the gvf_dcf module for steering rovers (airframes/gvf_dcf/gvf_dcf_rover.xml):
  start the motor, drive a standby circle, then the formation around WP_CIRCLE, at the speed of the
  flight-plan variable rover_speed (the rover_steering guidance's speed command). Register the neighbours
  from the ground (conf/formations/dcf_rover_3.json) before or while driving the "DCF formation" block.
  The same on Paparazzi before and after the 2025 GVF refactor. SPDX-License-Identifier: MIT OR Apache-2.0
-->
<flight_plan name="gvf_dcf rover formation" lat0="43.46223" lon0="1.27289" max_dist_from_home="500" ground_alt="185" security_height="0.3" alt="185.5">
  <waypoints>
    <waypoint name="HOME" x="0." y="0."/>
    <waypoint name="STDBY" x="-15." y="10."/>
    <waypoint name="CIRCLE" x="10." y="-5."/>
  </waypoints>
  <variables>
    <variable var="rover_speed" init="1.5" min="0." max="5." step="0.1" unit="m/s"/>
  </variables>
  <blocks>
    <block name="Wait GPS" strip_icon="gps.png">
      <call_once fun="NavKillThrottle()"/>
      <while cond="!GpsFixValid()"/>
    </block>
    <block name="Geo init" strip_icon="googleearth.png">
      <while cond="LessThan(NavBlockTime(), 5)"/>
      <call_once fun="NavSetGroundReferenceHere()"/>
      <call_once fun="NavSetAltitudeReferenceHere()"/>
    </block>
    <block name="Holding point">
      <call_once fun="NavKillThrottle()"/>
      <while cond="TRUE"/>
    </block>
    <block name="Start engine" strip_button="Start" strip_icon="on.png">
      <call_once fun="NavResurrect()"/>
      <call_once fun="autopilot_set_motors_on(TRUE)"/>
      <deroute block="Standby"/>
    </block>
    <!-- standby orbit: a plain GVF circle of the module (no GVF module needed) -->
    <block name="Standby" strip_button="Standby" strip_icon="home.png" pre_call="guidance_control.cmd.speed = rover_speed">
      <call fun="gvf_dcf_circle_wp(WP_STDBY, 5.)"/>
    </block>
    <!-- the formation: same call as with the upstream distributed_circular_formation module -->
    <block name="DCF formation" strip_button="DCF" pre_call="guidance_control.cmd.speed = rover_speed">
      <!-- without any datalink for 30 s, leave the formation for the standby circle -->
      <exception cond="datalink_time > 30" deroute="Standby"/>
      <call fun="distributed_circular(WP_CIRCLE)"/>
    </block>
    <block name="Stop" strip_button="Stop" strip_icon="off.png">
      <call_once fun="NavKillThrottle()"/>
      <while cond="TRUE"/>
    </block>
  </blocks>
</flight_plan>
