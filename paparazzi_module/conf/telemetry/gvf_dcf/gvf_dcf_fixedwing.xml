<!DOCTYPE telemetry SYSTEM "../telemetry.dtd">
<!--
  Telemetry for fixed-wing aircraft flying the gvf_dcf formation: what the ground station needs to show
  the aircraft, plus the formation's own messages. DCF (neighbour table, phases, desired angles, ages,
  errors) twice a second and GVF (the orbit flown now, for the GCS to draw it) once a second. To add the
  formation to a telemetry file of your own, the two lines to copy are the DCF and GVF ones.
  SPDX-License-Identifier: MIT OR Apache-2.0
-->
<telemetry>
  <process name="Ap">
    <mode name="default">
      <message name="ALIVE"               period="5."/>
      <message name="AUTOPILOT_VERSION"   period="11.1"/>
      <message name="PPRZ_MODE"           period="5."/>
      <message name="GPS"                 period="0.5"/>
      <message name="NAVIGATION"          period="0.5"/>
      <message name="NAVIGATION_REF"      period="9."/>
      <message name="ATTITUDE"            period="0.5"/>
      <message name="ESTIMATOR"           period="0.5"/>
      <message name="DESIRED"             period="1."/>
      <message name="ENERGY"              period="2."/>
      <message name="WP_MOVED"            period="1."/>
      <message name="SETTINGS"            period="5."/>
      <message name="DL_VALUE"            period="1.5"/>
      <message name="DATALINK_REPORT"     period="5.1"/>
      <message name="DCF"                 period="0.5"/>
      <message name="GVF"                 period="1."/>
    </mode>
    <mode name="minimal">
      <message name="ALIVE"               period="5."/>
      <message name="GPS"                 period="2."/>
      <message name="NAVIGATION"          period="2."/>
      <message name="DCF"                 period="2."/>
    </mode>
  </process>
  <process name="Fbw">
    <mode name="default">
      <message name="COMMANDS"            period="5."/>
      <message name="FBW_STATUS"          period="2."/>
    </mode>
  </process>
</telemetry>
