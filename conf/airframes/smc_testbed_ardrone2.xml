<!DOCTYPE airframe SYSTEM "airframe.dtd">

<!--
  The 3-DOF attitude test bed of "Robust Attitude Control for Quadrotors with
  External Disturbances" flown by the sliding-mode stabilization
  (stabilization_smc) and the paper's mixer (smc_motor_mixing), on an
  ardrone2-class board (ARM Cortex-A8, Linux). The quadrotor turns about a
  pivot 3 cm above its centre of mass; it never takes off, so test-bed mode
  runs the laws whenever the motors are on and picks the least collective
  that keeps every rotor at T_min (Eq. 38).
  Control rate 500 Hz (the paper's). The reference model is off so the laws
  see the commanded steps, as in the paper's experiments (Figs. 3-6).
  Install the modules into Paparazzi first: make install PAPARAZZI_HOME=...
  (docs/PAPARAZZI.md).
-->

<airframe name="smc_testbed_ardrone2">

  <description>Paper 3-DOF test bed: SMC_DOB attitude control with tuned gains (docs/TUNING.md), minimum-thrust mixer, 500 Hz, ardrone2 board</description>

  <firmware name="rotorcraft">
    <target name="ap" board="ardrone2">
      <module name="telemetry" type="transparent_udp"/>
    </target>
    <target name="nps" board="pc">
      <!-- telemetry to the local machine only (the logger of make nps-test) -->
      <module name="telemetry" type="nps">
        <configure name="MODEM_HOST" value="127.0.0.1"/>
        <configure name="MODEM_BROADCAST" value="FALSE"/>
      </module>
      <module name="fdm" type="jsbsim"/>
    </target>

    <configure name="PERIODIC_FREQUENCY" value="500"/>

    <module name="radio_control" type="datalink"/>
    <module name="actuators" type="ardrone2"/>
    <module name="imu" type="ardrone2"/>
    <module name="ahrs" type="float_cmpl_quat"/>
    <module name="ins" type="extended"/>
    <module name="gps" type="ublox"/>
    <module name="bat_voltage_ardrone2"/>

    <!-- the two SMC modules: replace stabilization int_quat and motor_mixing -->
    <module name="stabilization" type="smc"/>
    <module name="smc_motor_mixing"/>
  </firmware>

  <commands>
    <axis name="PITCH" failsafe_value="0"/>
    <axis name="ROLL" failsafe_value="0"/>
    <axis name="YAW" failsafe_value="0"/>
    <axis name="THRUST" failsafe_value="0"/>
  </commands>

  <servos driver="Default">
    <servo name="TOP_LEFT" no="0" min="0" neutral="1" max="500"/>
    <servo name="TOP_RIGHT" no="1" min="0" neutral="1" max="500"/>
    <servo name="BOTTOM_RIGHT" no="2" min="0" neutral="1" max="500"/>
    <servo name="BOTTOM_LEFT" no="3" min="0" neutral="1" max="500"/>
  </servos>

  <!-- the mixer writes actuators_pprz[] in servo order (section SMC_MOTOR_MIXING
       maps the paper's rotors 1-4 to the servos): the servos and NPS read it -->
  <command_laws>
    <call fun="smc_motor_mixing_run(autopilot_get_motors_on(),values)"/>
    <set servo="TOP_LEFT" value="actuators_pprz[SERVO_TOP_LEFT_IDX]"/>
    <set servo="TOP_RIGHT" value="actuators_pprz[SERVO_TOP_RIGHT_IDX]"/>
    <set servo="BOTTOM_RIGHT" value="actuators_pprz[SERVO_BOTTOM_RIGHT_IDX]"/>
    <set servo="BOTTOM_LEFT" value="actuators_pprz[SERVO_BOTTOM_LEFT_IDX]"/>
  </command_laws>

  <!-- the paper's test bed (CONTROL_SPEC section 2), SI units (no unit attribute:
       Paparazzi would try to convert them; the unit is in the description) -->
  <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">
    <define name="TESTBED" value="TRUE"/>
    <define name="USE_REF" value="FALSE"/>
    <!-- SMC with a per-axis disturbance observer, the best sliding-mode-family law on
         the tuner's training draws (docs/TUNING.md section 5; the tuned INDI beats it on
         the held-out draws). The defines below are the previous tuning round's, printed
         by tools/smc_design.py (options from-ini and airframe-law, docs/TUNING.md
         section 4) from that round's [law.smc_dob] section; not regenerated for issue 23.
         The paper's law and gains: LAW 2, PHI_BL 1, MU_* 6, LAMBDA_* 5, no DOB_*.
         PHI_BL is shared by every law: after switching law in flight, set it too. -->
    <define name="LAW" value="6" description="SMC_DOB"/>
    <define name="SWITCH" value="1" description="tanh(sigma / PHI_BL)"/>
    <define name="PHI_BL" value="2.10905"/>

    <define name="MASS" value="0.42" description="kg"/>
    <define name="ARM" value="0.18" description="m"/>
    <define name="JXX" value="1.8e-3" description="kg m^2"/>
    <define name="JYY" value="1.8e-3" description="kg m^2"/>
    <define name="JZZ" value="4.7e-3" description="kg m^2"/>
    <define name="JR" value="1.85e-5" description="kg m^2"/>
    <define name="KT" value="5.7e-6" description="N s^2"/>
    <define name="KM" value="1.7e-7" description="N m s^2"/>
    <define name="COM_OFFSET" value="0.03" description="m"/>
    <define name="GRAVITY" value="9.81" description="m/s^2"/>
    <define name="T_MIN" value="0.096" description="N"/>
    <define name="T_MAX" value="2.5" description="N"/>

    <define name="XI_PHI" value="0.5"/>
    <define name="XI_THETA" value="0.5"/>
    <define name="XI_PSI" value="0.5"/>
    <define name="MU_PHI" value="21.7208"/>
    <define name="MU_THETA" value="21.7208"/>
    <define name="MU_PSI" value="9.19104"/>
    <define name="LAMBDA_PHI" value="20.5976"/>
    <define name="LAMBDA_THETA" value="10.2988"/>
    <define name="LAMBDA_PSI" value="6.16302"/>
    <define name="DOB_L_PHI" value="32.9454"/>
    <define name="DOB_L_THETA" value="65.8908"/>
    <define name="DOB_L_PSI" value="2.49281"/>
    <define name="DOB_TAU_PHI" value="0.01"/>
    <define name="DOB_TAU_THETA" value="0.01"/>
    <define name="DOB_TAU_PSI" value="0.01"/>
    <define name="DOB_MAX_PHI" value="140.486"/>
    <define name="DOB_MAX_THETA" value="140.486"/>
    <define name="DOB_MAX_PSI" value="15.2549"/>
    <define name="ALPHA_PHI" value="11"/>
    <define name="ALPHA_THETA" value="11"/>
    <define name="ALPHA_PSI" value="11"/>
    <define name="BETA_PHI" value="13"/>
    <define name="BETA_THETA" value="13"/>
    <define name="BETA_PSI" value="13"/>

    <define name="TAU_F" value="1.0"/>
    <define name="F_MIN" value="0.1"/>
    <define name="F_MAX" value="10.0"/>
    <define name="ARM_THRESHOLD" value="0.017453293"/>

    <!-- the paper's command limits: -pi/3 <= phi_d <= 5 pi/12, |theta_d| <= pi/3 -->
    <define name="PHI_MIN" value="-1.0471976"/>
    <define name="PHI_MAX" value="1.3089969"/>
    <define name="THETA_MIN" value="-1.0471976"/>
    <define name="THETA_MAX" value="1.0471976"/>
  </section>

  <section name="SMC_MOTOR_MIXING" prefix="SMC_MOTOR_MIXING_">
    <define name="MAP_THRUST" value="0" description="motor command linear in rotor speed"/>
    <!-- ardrone2: NW (CW), NE (CCW), SE (CW), SW (CCW) = the paper's rotors 4, 3, 2, 1 -->
    <define name="SERVO_REAR_LEFT" value="SERVO_BOTTOM_LEFT_IDX"/>
    <define name="SERVO_REAR_RIGHT" value="SERVO_BOTTOM_RIGHT_IDX"/>
    <define name="SERVO_FRONT_RIGHT" value="SERVO_TOP_RIGHT_IDX"/>
    <define name="SERVO_FRONT_LEFT" value="SERVO_TOP_LEFT_IDX"/>
  </section>

  <!-- the RC setpoint limits of the stock reader (stabilization_attitude_read_rc) -->
  <section name="STABILIZATION_ATTITUDE" prefix="STABILIZATION_ATTITUDE_">
    <define name="SP_MAX_PHI" value="45" unit="deg"/>
    <define name="SP_MAX_THETA" value="45" unit="deg"/>
    <define name="SP_MAX_R" value="90" unit="deg/s"/>
    <define name="DEADBAND_A" value="0"/>
    <define name="DEADBAND_E" value="0"/>
    <define name="DEADBAND_R" value="250"/>
  </section>

  <section name="IMU" prefix="IMU_">
    <define name="BODY_TO_IMU_PHI" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_THETA" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_PSI" value="0." unit="deg"/>
  </section>

  <section name="AHRS" prefix="AHRS_">
    <define name="H_X" value="0.513081"/>
    <define name="H_Y" value="-0.00242783"/>
    <define name="H_Z" value="0.858336"/>
  </section>

  <section name="GUIDANCE_V" prefix="GUIDANCE_V_">
    <define name="HOVER_KP" value="283"/>
    <define name="HOVER_KD" value="82"/>
    <define name="HOVER_KI" value="13"/>
    <define name="NOMINAL_HOVER_THROTTLE" value="0.5"/>
  </section>

  <section name="GUIDANCE_H" prefix="GUIDANCE_H_">
    <define name="MAX_BANK" value="20" unit="deg"/>
    <define name="PGAIN" value="79"/>
    <define name="DGAIN" value="100"/>
    <define name="IGAIN" value="30"/>
  </section>

  <section name="SIMULATOR" prefix="NPS_">
    <define name="ACTUATOR_NAMES" value="nw_motor, ne_motor, se_motor, sw_motor" type="string[]"/>
    <define name="JSBSIM_MODEL" value="simple_ardrone2" type="string"/>
    <!-- the SMC mixer is not motor_mixing: NPS reads actuators_pprz[] -->
    <define name="NO_MOTOR_MIXING" value="TRUE"/>
  </section>

  <!-- the rig is flown in attitude mode only -->
  <section name="AUTOPILOT">
    <define name="MODE_STARTUP" value="AP_MODE_ATTITUDE_DIRECT"/>
    <define name="MODE_MANUAL" value="AP_MODE_ATTITUDE_DIRECT"/>
    <define name="MODE_AUTO1" value="AP_MODE_ATTITUDE_DIRECT"/>
    <define name="MODE_AUTO2" value="AP_MODE_ATTITUDE_DIRECT"/>
  </section>

  <section name="BAT">
    <define name="MILLIAMP_AT_FULL_THROTTLE" value="8700"/>
    <define name="CATASTROPHIC_BAT_LEVEL" value="9.3" unit="V"/>
    <define name="CRITIC_BAT_LEVEL" value="9.6" unit="V"/>
    <define name="LOW_BAT_LEVEL" value="9.7" unit="V"/>
    <define name="MAX_BAT_LEVEL" value="12.4" unit="V"/>
  </section>
</airframe>
