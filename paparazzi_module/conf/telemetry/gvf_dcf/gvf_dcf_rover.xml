<!DOCTYPE telemetry SYSTEM "../telemetry.dtd">
<!--
  Telemetry for rovers flying the gvf_dcf formation (rover firmware, process Main): what the ground
  station needs to show a rover, plus the formation's own messages, DCF twice a second and GVF once a
  second. SPDX-License-Identifier: MIT OR Apache-2.0
-->
<telemetry>
  <process name="Main">
    <mode name="default">
      <message name="AUTOPILOT_VERSION"      period="11.1"/>
      <message name="ROVER_STATUS"           period="1.2"/>
      <message name="ROTORCRAFT_FP"          period="0.25"/>
      <message name="ALIVE"                  period="2.1"/>
      <message name="DL_VALUE"               period="1.1"/>
      <message name="ROTORCRAFT_NAV_STATUS"  period="1.6"/>
      <message name="WP_MOVED"               period="1.3"/>
      <message name="GPS_INT"                period="0.25"/>
      <message name="INS_REF"                period="5.1"/>
      <message name="DATALINK_REPORT"        period="5.1"/>
      <message name="DCF"                    period="0.5"/>
      <message name="GVF"                    period="1."/>
    </mode>
  </process>
</telemetry>
