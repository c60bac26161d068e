<?xml version="1.0"?>
<!DOCTYPE telemetry SYSTEM "telemetry.dtd">
<!--
  Telemetry of the SMC airframes: the usual rotorcraft status messages, the
  SMC module's own messages (SMC_ATTITUDE, SMC_MIXER: conf/messages/smc_messages.xml,
  merged into pprzlink's messages by scripts/install_paparazzi.sh) and, in
  NPS only, the simulator truth (SMC_NPS_TRUTH) the comparison flights log.
-->
<telemetry>
  <process name="Main">
    <mode name="default" key_press="d">
      <message name="AUTOPILOT_VERSION"     period="11.1"/>
      <message name="DL_VALUE"              period="1.1"/>
      <message name="ROTORCRAFT_STATUS"     period="1.2"/>
      <message name="ROTORCRAFT_FP"         period="0.25"/>
      <message name="ALIVE"                 period="2.1"/>
      <message name="INS_REF"               period="5.1"/>
      <message name="ROTORCRAFT_NAV_STATUS" period="1.6"/>
      <message name="WP_MOVED"              period="1.3"/>
      <message name="GPS_INT"               period=".25"/>
      <message name="INS"                   period=".25"/>
      <message name="ENERGY"                period="2.5"/>
      <message name="DATALINK_REPORT"       period="5.1"/>
      <message name="STATE_FILTER_STATUS"   period="3.2"/>
      <message name="STAB_ATTITUDE"         period=".25"/>
      <message name="SMC_ATTITUDE"          period="0.02"/>
      <message name="SMC_MIXER"             period="0.02"/>
      <message name="SMC_NPS_TRUTH"         period="0.02"/>
      <message name="SMC_IDENT"             period="0.02"/>
    </mode>
  </process>
</telemetry>
