<?xml version="1.0"?>
<!--
  The SMC modules' own telemetry messages (class "telemetry"). The install
  step (scripts/install_paparazzi.sh, scripts/merge_messages.py) merges them
  into $PAPARAZZI_HOME/conf/messages.xml, which Paparazzi's build uses
  instead of pprzlink's messages.xml when it exists (top-level Makefile,
  CUSTOM_MESSAGES_XML). Ids 192, 194, 195, 212 are unused in pprzlink
  ac28897e79ac (messages.xml v1.0); the merge refuses an id that is taken.
  Angles in rad, rates in rad/s, torques in N m, thrusts in N.
-->
<smc_messages class="telemetry">
  <message name="SMC_ATTITUDE" id="192">
    <description>Sliding-mode attitude law (stabilization_smc), one control tick</description>
    <field name="time" type="float" unit="s">sys_time of the tick</field>
    <field name="law" type="uint8">law in force (enum smc_law: 0 SMC, 1 NTSMC, 2 SVNTSMC, 3 SVNTSMC_FA, 4 NTSMC_DOB, 5 SVNTSMC_DOB, 6 SMC_DOB, 7 ISMC, 8 INTSMC)</field>
    <field name="active" type="uint8" values="HELD|ACTIVE">laws running (1) or held reset on ground (0)</field>
    <field name="status" type="uint16">status bits SMC_STATUS_* of the core</field>
    <field name="bad_input" type="uint32">ticks with rejected input since init</field>
    <field name="att_cmd" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">commanded phi, theta, psi (before the reference model)</field>
    <field name="att_ref" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">x_d used by the law</field>
    <field name="att" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">measured phi, theta, psi</field>
    <field name="rates" type="float[3]" unit="rad/s" alt_unit="deg/s" alt_unit_coef="57.29578">measured body rates p, q, r</field>
    <field name="err" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">tracking errors e (yaw wrapped)</field>
    <field name="sigma" type="float[3]">sliding variables sigma_1..3</field>
    <field name="slope" type="float[3]">slope function f_1..3 (1 for the laws without one)</field>
    <field name="u" type="float[3]" unit="N.m">torques u2, u3, u4</field>
    <field name="cmd" type="int32[4]">COMMAND_ROLL, COMMAND_PITCH, COMMAND_YAW, COMMAND_THRUST written</field>
    <field name="dhat" type="float[3]" unit="rad/s^2">disturbance estimate of the observer laws (0 for the others)</field>
  </message>
  <message name="SMC_MIXER" id="194">
    <description>The SMC quadrotor mixer (smc_motor_mixing), one tick</description>
    <field name="flags" type="uint8">SMC_MIX_* flags: 1 collective moved, 2 yaw reduced, 4 roll/pitch reduced, 8 safe command, 16 bad input</field>
    <field name="motors_on" type="uint8" values="OFF|ON"/>
    <field name="thrust" type="float[4]" unit="N">rotor thrusts T1..T4</field>
    <field name="u" type="float[4]">achieved u1 (N), u2..u4 (N m)</field>
    <field name="omr" type="float" unit="rad/s">Omega1 - Omega2 + Omega3 - Omega4</field>
    <field name="motor_cmd" type="int16[4]">motor commands, rotor order 1..4</field>
    <field name="nb_saturation" type="uint32">ticks where desaturation gave something up</field>
    <field name="nb_safe" type="uint32">ticks with the safe command</field>
  </message>
  <message name="SMC_IDENT" id="212">
    <description>The identification manoeuvre (stabilization_smc_ident), one control tick: what tools/smc_identify.py reads</description>
    <field name="time" type="float" unit="s">control ticks since init / PERIODIC_FREQUENCY (the log's clock)</field>
    <field name="phase" type="uint8">enum smc_ident_phase after the tick: 0 idle, 1 running, 2 done, 3 aborted</field>
    <field name="axis" type="int8">axis excited or rested before (0 roll, 1 pitch, 2 yaw; -1 none)</field>
    <field name="exc_x" type="float" unit="N.m">excitation torque, roll</field>
    <field name="exc_y" type="float" unit="N.m">excitation torque, pitch</field>
    <field name="exc_z" type="float" unit="N.m">excitation torque, yaw</field>
    <field name="u_x" type="float" unit="N.m">commanded torque u2 (law + excitation)</field>
    <field name="u_y" type="float" unit="N.m">commanded torque u3</field>
    <field name="u_z" type="float" unit="N.m">commanded torque u4</field>
    <field name="ua_x" type="float" unit="N.m">torque the SMC mixer realised from them, roll</field>
    <field name="ua_y" type="float" unit="N.m">realised, pitch</field>
    <field name="ua_z" type="float" unit="N.m">realised, yaw</field>
    <field name="p" type="float" unit="rad/s">measured body rate p</field>
    <field name="q" type="float" unit="rad/s">measured body rate q</field>
    <field name="r" type="float" unit="rad/s">measured body rate r</field>
    <field name="phi" type="float" unit="rad">measured phi</field>
    <field name="theta" type="float" unit="rad">measured theta</field>
    <field name="psi" type="float" unit="rad">measured psi</field>
  </message>
  <message name="SMC_NPS_TRUTH" id="195">
    <description>NPS only (module smc_nps_truth): the attitude setpoint, the estimate and the simulator's true attitude, for any stabilization</description>
    <field name="time" type="float" unit="s">sys_time</field>
    <field name="in_flight" type="uint8"/>
    <field name="motors_on" type="uint8"/>
    <field name="att_sp" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">stabilization setpoint phi, theta, psi</field>
    <field name="att_est" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">state estimate (AHRS)</field>
    <field name="att_true" type="float[3]" unit="rad" alt_unit="deg" alt_unit_coef="57.29578">JSBSim attitude</field>
    <field name="rates_true" type="float[3]" unit="rad/s" alt_unit="deg/s" alt_unit_coef="57.29578">JSBSim body rates</field>
    <field name="alt" type="float" unit="m">JSBSim height above the NPS origin</field>
    <field name="motor_cmd" type="float[4]">commands fed to JSBSim (0..1), NPS actuator order</field>
  </message>
</smc_messages>
