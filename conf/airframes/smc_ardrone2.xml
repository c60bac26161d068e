<!DOCTYPE airframe SYSTEM "airframe.dtd">

<!--
  Free-flight ardrone2 flown by the sliding-mode stabilization
  (stabilization_smc) and the SMC mixer (smc_motor_mixing), for the real
  aircraft and for Paparazzi's simulator NPS (JSBSim model simple_ardrone2).
  The model values are those of conf/simulator/jsbsim/aircraft/simple_ardrone2.xml:
  m = 0.4 kg, Ixx = Iyy = 0.005, Izz = 0.010 slug ft^2 (6.779e-3, 1.3558e-2 kg m^2),
  rotors at (+-4.87, +-4.87) in (arm 0.175 m), thrust 0.35 lbf = 1.5569 N
  per rotor at full command and linear in it, yaw couple 0.1 m x thrust,
  centre of mass in the rotor plane, no rotor dynamics. Gains: docs/PAPARAZZI.md
  section 10 (how they follow from this model).
  NPS: MODE_STARTUP is AP_MODE_NAV and the flight plan starts the motors,
  so it flies without RC and GCS (make nps-test).
  Install the modules into Paparazzi first: make install PAPARAZZI_HOME=...
-->

<airframe name="smc_ardrone2">

  <description>ardrone2 free flight: SMC-family attitude control (SMC_DOB), flight-mode SMC mixer, 512 Hz</description>

  <firmware name="rotorcraft">
    <target name="ap" board="ardrone2">
      <module name="telemetry" type="transparent_udp"/>
      <!-- the local magnetic field from the WMM at the GPS position, for the
           invariant filter; not in NPS, whose magnetometer sees the INS_H /
           AHRS_H field of this airframe: geo_mag's WMM field differs from it by
           0.6 deg of heading, which the filter turns into up to 0.35 deg of
           roll error in every pitch step (docs/PAPARAZZI.md 11) -->
      <module name="geo_mag"/>
    </target>
    <target name="nps" board="pc">
      <!-- telemetry to the local machine only (the logger of make nps-test) -->
      <module name="telemetry" type="nps">
        <configure name="MODEM_HOST" value="127.0.0.1"/>
        <configure name="MODEM_BROADCAST" value="FALSE"/>
      </module>
      <module name="fdm" type="jsbsim"/>
      <module name="smc_nps_truth"/>
      <module name="smc_nps_run"/>
    </target>

    <configure name="PERIODIC_FREQUENCY" value="512"/>

    <module name="radio_control" type="datalink"/>
    <module name="actuators" type="ardrone2"/>
    <module name="imu" type="ardrone2"/>
    <module name="gps" type="ublox"/>
    <!-- attitude and position from one invariant filter that models the
         acceleration from GPS velocity: int_cmpl_quat + ins extended let the
         accelerometer pull the attitude in accelerated flight (true roll 20 deg
         for an estimated 15, 5 deg off after the return to 0; docs/PAPARAZZI.md 12) -->
    <module name="ins" type="float_invariant"/>
    <module name="bat_voltage_ardrone2"/>
    <module name="air_data"/>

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

  <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">
    <define name="TESTBED" value="FALSE"/>
    <define name="USE_REF" value="TRUE"/>
    <define name="LAW" value="SMC_LAW_SMC_DOB" description="any enum smc_law name"/>
    <define name="SWITCH" value="1" description="tanh(sigma / PHI_BL)"/>
    <define name="PHI_BL" value="1.0"/>

    <define name="MASS" value="0.4" description="kg"/>
    <define name="ARM" value="0.175" description="m, centre to rotor"/>
    <define name="JXX" value="6.779e-3" description="kg m^2"/>
    <define name="JYY" value="6.779e-3" description="kg m^2"/>
    <define name="JZZ" value="1.3558e-2" description="kg m^2"/>
    <define name="JR" value="0.0" description="kg m^2: no rotor dynamics in the model"/>
    <define name="KT" value="5.7e-6" description="N s^2 (rotor speed estimate only)"/>
    <define name="KM" value="5.7e-7" description="N m s^2: KM/KT = 0.1 m, the model's yaw couple"/>
    <define name="COM_OFFSET" value="0.0" description="m: free flight, CoM in the rotor plane"/>
    <define name="GRAVITY" value="9.81" description="m/s^2"/>
    <define name="T_MIN" value="0.05" description="N: idle"/>
    <define name="T_MAX" value="1.5569" description="N: full command"/>
    <define name="IN_FLIGHT_THRUST" value="0.25" description="N: collective under which the laws are held"/>

    <define name="XI_PHI" value="0.5"/>
    <define name="XI_THETA" value="0.5"/>
    <define name="XI_PSI" value="0.5"/>
    <define name="MU_PHI" value="8.0"/>
    <define name="MU_THETA" value="8.0"/>
    <define name="MU_PSI" value="4.0"/>
    <define name="LAMBDA_PHI" value="6.0"/>
    <define name="LAMBDA_THETA" value="6.0"/>
    <define name="LAMBDA_PSI" value="3.0"/>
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

    <define name="PHI_MIN" value="-0.7853982"/>
    <define name="PHI_MAX" value="0.7853982"/>
    <define name="THETA_MIN" value="-0.7853982"/>
    <define name="THETA_MAX" value="0.7853982"/>

    <define name="REF_OMEGA_P" value="8.0"/>
    <define name="REF_OMEGA_Q" value="8.0"/>
    <define name="REF_OMEGA_R" value="4.0"/>
    <define name="REF_MAX_P" value="4.0"/>
    <define name="REF_MAX_Q" value="4.0"/>
    <define name="REF_MAX_R" value="2.0"/>
    <define name="REF_MAX_PDOT" value="30.0"/>
    <define name="REF_MAX_QDOT" value="30.0"/>
    <define name="REF_MAX_RDOT" value="8.0"/>
  </section>

  <section name="SMC_MOTOR_MIXING" prefix="SMC_MOTOR_MIXING_">
    <define name="MAP_THRUST" value="1" description="the model's thrust is linear in the command"/>
    <define name="T_FULL" value="1.5569" description="N per rotor at MAX_PPRZ"/>
    <define name="THRUST_FULL" value="6.2276" description="N: collective at COMMAND_THRUST = MAX_PPRZ (4 T_FULL)"/>
    <define name="FAILSAFE_THRUST" value="3.53" description="N: 0.9 m g, a slow descent"/>
    <!-- ardrone2: NW (CW), NE (CCW), SE (CW), SW (CCW) = the paper's rotors 4, 3, 2, 1 -->
    <define name="SERVO_REAR_LEFT" value="SERVO_BOTTOM_LEFT_IDX"/>
    <define name="SERVO_REAR_RIGHT" value="SERVO_BOTTOM_RIGHT_IDX"/>
    <define name="SERVO_FRONT_RIGHT" value="SERVO_TOP_RIGHT_IDX"/>
    <define name="SERVO_FRONT_LEFT" value="SERVO_TOP_LEFT_IDX"/>
  </section>

  <section name="STABILIZATION_ATTITUDE" prefix="STABILIZATION_ATTITUDE_">
    <define name="SP_MAX_PHI" value="45" unit="deg"/>
    <define name="SP_MAX_THETA" value="45" unit="deg"/>
    <define name="SP_MAX_R" value="90" unit="deg/s"/>
    <define name="DEADBAND_A" value="0"/>
    <define name="DEADBAND_E" value="0"/>
    <define name="DEADBAND_R" value="250"/>
  </section>

  <section name="IMU" prefix="IMU_">
    <define name="ACCEL_X_NEUTRAL" value="2048"/>
    <define name="ACCEL_Y_NEUTRAL" value="2048"/>
    <define name="ACCEL_Z_NEUTRAL" value="2048"/>
    <define name="MAG_X_NEUTRAL" value="0"/>
    <define name="MAG_Y_NEUTRAL" value="0"/>
    <define name="MAG_Z_NEUTRAL" value="-180"/>
    <define name="MAG_X_SENS" value="16." integer="16"/>
    <define name="MAG_Y_SENS" value="16." integer="16"/>
    <define name="MAG_Z_SENS" value="16." integer="16"/>
    <define name="BODY_TO_IMU_PHI" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_THETA" value="0." unit="deg"/>
    <define name="BODY_TO_IMU_PSI" value="0." unit="deg"/>
  </section>

  <section name="AHRS" prefix="AHRS_">
    <define name="H_X" value="0.513081"/>
    <define name="H_Y" value="-0.00242783"/>
    <define name="H_Z" value="0.858336"/>
  </section>

  <section name="INS" prefix="INS_">
    <define name="SONAR_MAX_RANGE" value="2.2"/>
    <!-- speed error on attitude, 3x Paparazzi's default 2: the attitude error
         the filter keeps after each 15 deg step decays 3x faster (true hold
         error 0.061 deg for 0.036 estimated, against 0.109 / 0.023 with 2, one
         nominal smc_dob flight; docs/PAPARAZZI.md 11) -->
    <define name="INV_LV" value="6"/>
    <!-- local magnetic field of the invariant filter (the AHRS section's values) -->
    <define name="H_X" value="0.513081"/>
    <define name="H_Y" value="-0.00242783"/>
    <define name="H_Z" value="0.858336"/>
  </section>

  <!-- hover: m g / THRUST_FULL = 3.924 / 6.2276 = 0.63 -->
  <section name="GUIDANCE_V" prefix="GUIDANCE_V_">
    <define name="HOVER_KP" value="283"/>
    <define name="HOVER_KD" value="82"/>
    <define name="HOVER_KI" value="13"/>
    <define name="NOMINAL_HOVER_THROTTLE" value="0.63"/>
    <define name="ADAPT_THROTTLE_ENABLED" value="FALSE"/>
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
    <!-- Milspec turbulence scaled by the wind speed (0 without wind) -->
    <define name="TURBULENCE_SEVERITY" value="3"/>
  </section>

  <section name="AUTOPILOT">
    <define name="MODE_STARTUP" value="AP_MODE_NAV"/>
    <define name="MODE_MANUAL" value="AP_MODE_ATTITUDE_DIRECT"/>
    <define name="MODE_AUTO1" value="AP_MODE_ATTITUDE_Z_HOLD"/>
    <define name="MODE_AUTO2" value="AP_MODE_NAV"/>
  </section>

  <section name="BAT">
    <define name="MILLIAMP_AT_FULL_THROTTLE" value="8700"/>
    <define name="CATASTROPHIC_BAT_LEVEL" value="9.3" unit="V"/>
    <define name="CRITIC_BAT_LEVEL" value="9.6" unit="V"/>
    <define name="LOW_BAT_LEVEL" value="9.7" unit="V"/>
    <define name="MAX_BAT_LEVEL" value="12.4" unit="V"/>
  </section>
</airframe>
