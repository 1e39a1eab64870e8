<!DOCTYPE flight_plan SYSTEM "../flight_plan.dtd">
<!--
  Example flight plan for the gvf_dcf module: standby orbits (plain GVF circle and ellipse, as the
  paper's aircraft flew before the formation started) and the formation block around WP_CIRCLE.
  Register the neighbours from the ground (dcfInitTables.py with conf/formations/dcf_paper_3ac.json)
  before or while flying the "DCF formation" block. SPDX-License-Identifier: MIT OR Apache-2.0
-->
<flight_plan name="gvf_dcf formation" lat0="43.46223" lon0="1.27289" max_dist_from_home="1000" ground_alt="185" security_height="25" alt="215">
  <!-- The paper's aircraft flew 30, 32 and 35 m above the ground: the waypoints are at 30 m and each
       aircraft adds its own DCF_ALT_SEP (m, default 0) in the standby and formation blocks, e.g.
       make AIRCRAFT=DCF_NPS_22 USER_CFLAGS=-DDCF_ALT_SEP=2 ... (scripts/paparazzi-flight: 0, 2, 5) -->
  <header>
#ifndef DCF_ALT_SEP
#define DCF_ALT_SEP 0.f
#endif
/* the ellipse of the "DCF ellipse formation" block: semi-axes [m] and clockwise rotation [rad] */
#ifndef DCF_ELLIPSE_A
#define DCF_ELLIPSE_A 160.f
#endif
#ifndef DCF_ELLIPSE_B
#define DCF_ELLIPSE_B 80.f
#endif
#ifndef DCF_ELLIPSE_ALPHA
#define DCF_ELLIPSE_ALPHA 0.5236f
#endif
  </header>
  <waypoints>
    <waypoint name="HOME" x="0." y="0."/>
    <waypoint name="STDBY" x="-150." y="100."/>
    <waypoint name="CIRCLE" x="50." y="-50."/>
    <waypoint name="CLIMB" x="-100." y="0."/>
    <waypoint name="AF" x="-200." y="-50." alt="215."/>
    <waypoint name="TD" x="-20." y="-50." alt="185."/>
  </waypoints>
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
    <!-- standby orbits flown by the GVF of the Rust library (ke, kn, s of the module) -->
    <block name="GVF standby circle" strip_button="GVF circle" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_STDBY) + DCF_ALT_SEP, 0.)">
      <call fun="gvf_dcf_circle_wp(WP_STDBY, 80.)"/>
    </block>
    <block name="GVF standby ellipse" strip_button="GVF ellipse" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_STDBY) + DCF_ALT_SEP, 0.)">
      <!-- alpha in radians, as the GVF module's gvf_ellipse_wp (0.5236 rad = 30 degrees clockwise) -->
      <call fun="gvf_dcf_ellipse_wp(WP_STDBY, 120., 70., 0.5236)"/>
    </block>
    <!-- the formation: same call as with the upstream distributed_circular_formation module -->
    <block name="DCF formation" strip_button="DCF" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_CIRCLE) + DCF_ALT_SEP, 0.)">
      <!-- the formation lives on the ground link (DCF_REG_TABLE) and the air-to-air phases: without any
           datalink for 30 s, leave it for the standby orbit -->
      <exception cond="datalink_time > 30" deroute="GVF standby circle"/>
      <call fun="distributed_circular(WP_CIRCLE)"/>
    </block>
    <!-- the formation on an ellipse: by default semi-axes 160 m (along east before the rotation) and
         80 m, turned 0.5236 rad (30 degrees) clockwise (DCF_ELLIPSE_A, _B, _ALPHA in the header);
         every aircraft of the formation flies the same one -->
    <block name="DCF ellipse formation" strip_button="DCF ellipse" pre_call="NavVerticalAutoThrottleMode(0.); NavVerticalAltitudeMode(WaypointAlt(WP_CIRCLE) + DCF_ALT_SEP, 0.)">
      <exception cond="datalink_time > 30" deroute="GVF standby circle"/>
      <call fun="distributed_elliptical(WP_CIRCLE, DCF_ELLIPSE_A, DCF_ELLIPSE_B, DCF_ELLIPSE_ALPHA)"/>
    </block>
    <block name="Land" strip_button="Land (AF-TD)" strip_icon="land-right.png">
      <circle wp="AF" radius="nav_radius" alt="WaypointAlt(WP_AF)" until="NavCircleCount() > 0.5"/>
      <go from="AF" hmode="route" vmode="glide" wp="TD"/>
      <attitude roll="0.0" vmode="throttle" throttle="0.0" until="FALSE"/>
    </block>
  </blocks>
</flight_plan>
