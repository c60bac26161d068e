<!DOCTYPE flight_plan SYSTEM "flight_plan.dtd">

<!--
  Attitude steps for the NPS comparison flights (make nps-test): no RC, no GCS.
  MODE_STARTUP is AP_MODE_NAV, the flight plan starts the motors
  (NavResurrect), takes off to 3 m, holds hover, then commands roll and pitch
  steps of +-15 deg (4 s each: stage_time counts whole seconds, "> 3" ends
  after 4), altitude held, and a 90 deg heading step and back (6 s each,
  roll and pitch held at 0), 44 s in all; tools/ppz/nps_summary.py measures
  from the first step (|setpoint| > 5 deg) over these 44 s.
  max_dist_from_home is large on purpose: with 4 m/s of wind and the steps
  the vehicle drifts some 200 m in a flight, and the "too far from home"
  switch to AP_MODE_HOME then asks for 40 deg banks at full collective
  (every controller hit the ground there in a first version).
-->
<flight_plan alt="150" ground_alt="147" lat0="43 33 50.83" lon0="1 28 52.61" max_dist_from_home="1000" name="SMC NPS attitude steps" security_height="1">
  <header>
#include "autopilot.h"
  </header>
  <waypoints>
    <waypoint name="HOME" x="0.0" y="0.0"/>
    <waypoint name="CLIMB" x="0.0" y="0.0" height="3.0"/>
    <waypoint name="TD" x="0.0" y="0.0"/>
  </waypoints>
  <blocks>
    <block name="Wait GPS">
      <call_once fun="NavKillThrottle()"/>
      <while cond="!GpsFixValid()"/>
    </block>
    <block name="Geo init">
      <while cond="LessThan(NavBlockTime(), 2)"/>
      <call_once fun="NavSetGroundReferenceHere()"/>
    </block>
    <block name="Start Engine">
      <call_once fun="NavResurrect()"/>
      <attitude pitch="0" roll="0" throttle="0" vmode="throttle" until="stage_time @GT 1"/>
    </block>
    <block name="Takeoff">
      <exception cond="stateGetPositionEnu_f() @DEREF z @GT 2.5" deroute="hover"/>
      <call_once fun="NavSetWaypointHere(WP_CLIMB)"/>
      <stay vmode="climb" climb="1.0" wp="CLIMB"/>
    </block>
    <block name="hover">
      <stay wp="CLIMB" height="3.0" until="stage_time @GT 4"/>
    </block>
    <block name="steps">
      <attitude roll="15" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="-15" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="15" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="-15" vmode="alt" height="3.0" until="stage_time @GT 3"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 3"/>
    </block>
    <block name="yaw">
      <call_once fun="nav_set_heading_deg(90)"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 5"/>
      <call_once fun="nav_set_heading_deg(0)"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 5"/>
    </block>
    <!-- level, altitude held, no position recovery: after 44 s of steps the
         vehicle is some 20 m away, and NAV's position hold would then ask
         for 40 deg banks (with any controller) -->
    <block name="end">
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="FALSE"/>
    </block>
  </blocks>
</flight_plan>
