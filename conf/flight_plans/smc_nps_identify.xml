<!DOCTYPE flight_plan SYSTEM "flight_plan.dtd">

<!--
  The identification manoeuvre in NPS (docs/TUNING.md section 1): the start
  of smc_nps_steps.xml (motors, take-off to 3 m, hover), then the block
  "identify" starts the manoeuvre of module stabilization_smc_ident
  (stabilization_smc_ident_start()) and holds level at 3 m while it runs
  (3 axes x (250 + 127 x 5) ticks + 250 = 2905 ticks, 5.8 s at 500 Hz; the
  block waits 8 s), then level hold. Needs the module stabilization_smc_ident
  in the airframe. The same block can be pasted into any rotorcraft flight
  plan that flies the SMC stabilization.
-->
<flight_plan alt="150" ground_alt="147" lat0="43 33 50.83" lon0="1 28 52.61" max_dist_from_home="1000" name="SMC NPS identification" security_height="1">
  <header>
#include "autopilot.h"
#include "modules/stabilization/stabilization_smc_ident.h"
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
    <block name="identify">
      <call_once fun="stabilization_smc_ident_start()"/>
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="stage_time @GT 8"/>
    </block>
    <!-- level, altitude held, no position recovery (as smc_nps_steps.xml) -->
    <block name="end">
      <attitude roll="0" pitch="0" vmode="alt" height="3.0" until="FALSE"/>
    </block>
  </blocks>
</flight_plan>
