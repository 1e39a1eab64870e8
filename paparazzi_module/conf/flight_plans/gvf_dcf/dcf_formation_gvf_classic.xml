<!DOCTYPE flight_plan SYSTEM "../flight_plan.dtd">
<!--
  The example flight plan (dcf_formation.xml) for an airframe that also loads Paparazzi's GVF module on
  Paparazzi since the 2025 GVF refactor, where the GVF module is gvf_classic and its flight-plan functions
  are nav_gvf_*: the standby orbit is gvf_classic's ellipse, and the formation flies gvf_classic's
  direction and ellipse gains (the GVF tab's "direction", "ell_ke", "ell_kn") and its roll gain (gvf_common's
  k_roll). On older Paparazzi (gvf_module, gvf_ellipse_wp) use dcf_formation_gvf_module.xml.
  SPDX-License-Identifier: MIT OR Apache-2.0
-->
<flight_plan name="gvf_dcf formation, gvf_classic standby" lat0="43.46223" lon0="1.27289" max_dist_from_home="1000" ground_alt="185" security_height="25" alt="260">
  <waypoints>
    <waypoint name="HOME" x="0." y="0."/>
    <waypoint name="STDBY" x="-150." y="100."/>
    <waypoint name="CIRCLE" x="50." y="-50."/>
    <waypoint name="CLIMB" x="-100." y="0."/>
    <waypoint name="AF" x="-200." y="-50." alt="215."/>
    <waypoint name="TD" x="-20." y="-50." alt="185."/>
  </waypoints>
  <modules>
    <module name="gvf_classic"/>
  </modules>
  <blocks>
    <block name="Wait GPS">
      <set var="autopilot.kill_throttle" value="1"/>
      <while cond="!GpsFixValid()"/>
    </block>
    <block name="Geo init">
      <while cond="LessThan(NavBlockTime(), 10)"/>
      <call_once fun="NavSetGroundReferenceHere()"/>
    </block>
    <block name="Holding point">
      <set var="autopilot.kill_throttle" value="1"/>
      <attitude roll="0" throttle="0" vmode="throttle" until="FALSE"/>
    </block>
    <block name="Takeoff" strip_button="Takeoff (wp CLIMB)" strip_icon="takeoff.png">
      <exception cond="GetPosAlt() > GetAltRef() + 25" deroute="Standby"/>
      <set var="autopilot.kill_throttle" value="0"/>
      <set var="autopilot.flight_time" value="0"/>
      <!-- the static autopilot keeps the throttle at 0 until launch (in NPS nothing else sets it) -->
      <set var="autopilot.launch" value="1"/>
      <go wp="CLIMB" vmode="throttle" throttle="1.0" pitch="15"/>
    </block>
    <block name="Standby" strip_button="Standby" strip_icon="home.png">
      <circle wp="STDBY" radius="nav_radius"/>
    </block>
    <!-- standby orbit flown by the GVF module -->
    <block name="GVF standby circle" strip_button="GVF circle" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_STDBY), 0.)">
      <call fun="nav_gvf_ellipse_wp(WP_STDBY, 80., 80., 0.)"/>
    </block>
    <!-- the formation: same call as with the upstream distributed_circular_formation module -->
    <block name="DCF formation" strip_button="DCF" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_CIRCLE), 0.)">
      <!-- the formation lives on the ground link (DCF_REG_TABLE) and the air-to-air phases: without any
           datalink for 30 s, leave it for the standby orbit -->
      <exception cond="datalink_time > 30" deroute="GVF standby circle"/>
      <call fun="distributed_circular(WP_CIRCLE)"/>
    </block>
    <block name="Land" strip_button="Land (AF-TD)" strip_icon="land-right.png">
      <circle wp="AF" radius="nav_radius" alt="WaypointAlt(WP_AF)" until="NavCircleCount() > 0.5"/>
      <go from="AF" hmode="route" vmode="glide" wp="TD"/>
      <attitude roll="0.0" vmode="throttle" throttle="0.0" until="FALSE"/>
    </block>
  </blocks>
</flight_plan>
