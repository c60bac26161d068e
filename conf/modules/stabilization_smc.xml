<!DOCTYPE module SYSTEM "module.dtd">

<module name="stabilization_smc" dir="stabilization" task="control">
  <doc>
    <description>
      Sliding-mode attitude stabilization for rotorcraft (SMC, NTSMC and
      slope-varying NTSMC), after "Robust Attitude Control for Quadrotors with
      External Disturbances", with the corrections of docs/spec/CONTROL_SPEC.md.
      Replaces the stock attitude controllers (stabilization_int_quat, ...):
      implements stabilization_attitude_enter/run of
      firmwares/rotorcraft/stabilization/stabilization_attitude.h.
      The commands are torques: COMMAND_ROLL = u2 / U_MAX_ROLL * MAX_PPRZ
      (pitch, yaw alike), meant for the smc_motor_mixing module (the paper's
      mixer), which inverts this scaling.
      Runtime tuning: every gain per axis, the law, the switching function,
      the boundary layer and the slope function through dl_settings whose
      handlers validate the whole gain set; a refused value keeps the gains
      in force and the GCS reads the kept value back.
      Telemetry: the module's own SMC_ATTITUDE (conf/messages/smc_messages.xml,
      merged into conf/messages.xml by the install: time, law, laws active,
      status, bad-input counter, commanded attitude, reference x_d, attitude,
      body rates, errors, sigma, slope function f, torques u2..u4, commands);
      see docs/PAPARAZZI.md.
      The law is an airframe define by its enum smc_law name
      (LAW = SMC_LAW_SVNTSMC_FA, ...), or its number.
      All airframe values are SI (rad, rad/s, N, N m); defaults are the
      paper's 3-DOF test bed.
    </description>
    <section name="STABILIZATION_SMC" prefix="STABILIZATION_SMC_">
      <define name="MASS" value="0.42" unit="kg" description="vehicle mass m"/>
      <define name="ARM" value="0.18" unit="m" description="rotor arm L (rotor to centre)"/>
      <define name="JXX" value="1.8e-3" unit="kg m^2" description="inertia about body x"/>
      <define name="JYY" value="1.8e-3" unit="kg m^2" description="inertia about body y"/>
      <define name="JZZ" value="4.7e-3" unit="kg m^2" description="inertia about body z"/>
      <define name="JR" value="1.85e-5" unit="kg m^2" description="rotor inertia Jr (0 disables the gyroscopic terms)"/>
      <define name="KT" value="5.7e-6" unit="N s^2" description="thrust coefficient kT, T_i = kT Omega_i^2"/>
      <define name="KM" value="1.7e-7" unit="N m s^2" description="drag-torque coefficient kM, M_i = kM Omega_i^2"/>
      <define name="COM_OFFSET" value="3e-2" unit="m" description="c: pivot (centre of rotation) to centre of mass along +z body; 0 in free flight"/>
      <define name="GRAVITY" value="9.81" unit="m/s^2" description="g"/>
      <define name="LAW" value="1" description="attitude law: 0 SMC, 1 NTSMC, 2 SVNTSMC (slope-varying NTSMC, the paper's), 3 SVNTSMC_FA (slope-varying NTSMC keeping the switching authority k mu; not the paper's), 4 NTSMC_DOB, 5 SVNTSMC_DOB, 6 SMC_DOB (the law with a per-axis disturbance observer, DOB_*), 7 ISMC, 8 INTSMC (the SMC / NTSMC surface realised incrementally from the measured angular acceleration, INDI-like; INCR_*)"/>
      <define name="SWITCH" value="1" description="switching function: 0 sign(sigma), 1 tanh(sigma/PHI_BL)"/>
      <define name="PHI_BL" value="1.0" description="boundary layer Phi of tanh(sigma/Phi), &gt; 0"/>
      <define name="XI_PHI" value="0.5" description="NTSMC/SVNTSMC surface gain xi, &gt; 0, roll"/>
      <define name="XI_THETA" value="0.5" description="NTSMC/SVNTSMC surface gain xi, &gt; 0, pitch"/>
      <define name="XI_PSI" value="0.5" description="NTSMC/SVNTSMC surface gain xi, &gt; 0, yaw"/>
      <define name="MU_PHI" value="6.0" description="switching gain mu, &gt; 0, roll"/>
      <define name="MU_THETA" value="6.0" description="switching gain mu, &gt; 0, pitch"/>
      <define name="MU_PSI" value="6.0" description="switching gain mu, &gt; 0, yaw"/>
      <define name="LAMBDA_PHI" value="5.0" unit="1/s" description="SMC surface slope lambda, &gt; 0, roll"/>
      <define name="LAMBDA_THETA" value="5.0" unit="1/s" description="SMC surface slope lambda, &gt; 0, pitch"/>
      <define name="LAMBDA_PSI" value="5.0" unit="1/s" description="SMC surface slope lambda, &gt; 0, yaw"/>
      <define name="ALPHA_PHI" value="11" description="odd integer alpha, alpha &lt; beta &lt; 2 alpha (r = beta/alpha), roll"/>
      <define name="ALPHA_THETA" value="11" description="odd integer alpha, alpha &lt; beta &lt; 2 alpha (r = beta/alpha), pitch"/>
      <define name="ALPHA_PSI" value="11" description="odd integer alpha, alpha &lt; beta &lt; 2 alpha (r = beta/alpha), yaw"/>
      <define name="BETA_PHI" value="13" description="odd integer beta, roll"/>
      <define name="BETA_THETA" value="13" description="odd integer beta, pitch"/>
      <define name="BETA_PSI" value="13" description="odd integer beta, yaw"/>
      <define name="DOB_L_PHI" value="30.0" unit="1/s" description="disturbance-observer gain L of the *_DOB laws, &gt; 0 and L / PERIODIC_FREQUENCY &lt; 2, roll"/>
      <define name="DOB_L_THETA" value="30.0" unit="1/s" description="disturbance-observer gain L of the *_DOB laws, &gt; 0 and L / PERIODIC_FREQUENCY &lt; 2, pitch"/>
      <define name="DOB_L_PSI" value="30.0" unit="1/s" description="disturbance-observer gain L of the *_DOB laws, &gt; 0 and L / PERIODIC_FREQUENCY &lt; 2, yaw"/>
      <define name="DOB_TAU_PHI" value="0.02" unit="s" description="low-pass time constant of the disturbance estimate, &gt;= 0 (0: none), roll"/>
      <define name="DOB_TAU_THETA" value="0.02" unit="s" description="low-pass time constant of the disturbance estimate, &gt;= 0 (0: none), pitch"/>
      <define name="DOB_TAU_PSI" value="0.02" unit="s" description="low-pass time constant of the disturbance estimate, &gt;= 0 (0: none), yaw"/>
      <define name="DOB_MAX_PHI" value="200.0" unit="rad/s^2" description="clamp of the disturbance estimate, &gt; 0, roll"/>
      <define name="DOB_MAX_THETA" value="200.0" unit="rad/s^2" description="clamp of the disturbance estimate, &gt; 0, pitch"/>
      <define name="DOB_MAX_PSI" value="200.0" unit="rad/s^2" description="clamp of the disturbance estimate, &gt; 0, yaw"/>
      <define name="INCR_WN" value="50.265482" unit="rad/s" description="ISMC/INTSMC second-order gyro and actuator filter natural frequency (2 pi 8 Hz), &gt; 0 and INCR_WN / PERIODIC_FREQUENCY &lt; pi"/>
      <define name="INCR_ZETA" value="0.70710678" description="ISMC/INTSMC filter damping ratio, 0 &lt; INCR_ZETA &lt;= 10"/>
      <define name="INCR_ACT_TAU" value="0.02" unit="s" description="ISMC/INTSMC first-order actuator (rotor) model time constant, &gt;= 0 (0: none); the rotors' speed lag"/>
      <define name="TAU_F" value="1.0" unit="s" description="SVNTSMC slope-function time constant tau_f"/>
      <define name="F_MIN" value="0.1" description="lower clamp of the slope-function start f0, 0 &lt; F_MIN &lt;= 1"/>
      <define name="F_MAX" value="10.0" description="upper clamp of f0 (and f0 of a step from rest), &gt;= 1"/>
      <define name="ARM_THRESHOLD" value="0.017453293" unit="rad" description="commanded step that re-arms an axis (1 deg)"/>
      <define name="PHI_MIN" value="-1.0471976" unit="rad" description="roll setpoint lower limit (-pi/3)"/>
      <define name="PHI_MAX" value="1.308997" unit="rad" description="roll setpoint upper limit (5 pi/12)"/>
      <define name="THETA_MIN" value="-1.0471976" unit="rad" description="pitch setpoint lower limit (-pi/3)"/>
      <define name="THETA_MAX" value="1.0471976" unit="rad" description="pitch setpoint upper limit (pi/3)"/>
      <define name="HOLD_TICKS" value="10" unit="ticks" description="bad input: ticks the last valid command is held before the safe command"/>
      <define name="TESTBED" value="1" unit="bool" description="1 (TRUE): 3-DOF test bed (laws run while motors on, Eq. 38 collective); 0 (FALSE): flight (in_flight, COMMAND_THRUST collective)"/>
      <define name="IN_FLIGHT_THRUST" value="0.384" unit="N" description="flight mode: collective (COMMAND_THRUST / MAX_PPRZ * SMC_MOTOR_MIXING_THRUST_FULL) under which the laws are held reset with zero torque even when Paparazzi reports in_flight; default 4 T_MIN (every rotor at idle)"/>
      <define name="T_MIN" value="0.096" unit="N" description="minimum rotor thrust"/>
      <define name="T_MAX" value="2.5" unit="N" description="maximum rotor thrust"/>
      <define name="U_MAX_ROLL" value="0.6119" unit="N m" description="roll torque at |COMMAND_ROLL| = MAX_PPRZ (torque scaling); default (sqrt2/2) ARM 2 (T_MAX - T_MIN), the most two rotors at T_MAX and two at T_MIN can give"/>
      <define name="U_MAX_PITCH" value="0.6119" unit="N m" description="pitch torque at |COMMAND_PITCH| = MAX_PPRZ; default (sqrt2/2) ARM 2 (T_MAX - T_MIN)"/>
      <define name="U_MAX_YAW" value="0.1434" unit="N m" description="yaw torque at |COMMAND_YAW| = MAX_PPRZ; default (KM/KT) 2 (T_MAX - T_MIN)"/>
      <define name="USE_REF" value="1" unit="bool" description="1: second-order reference model on the setpoint; 0: raw setpoint to the law (the paper's steps)"/>
      <define name="REF_OMEGA_P" value="10.0" unit="rad/s" description="reference model natural frequency, roll"/>
      <define name="REF_ZETA_P" value="0.9" description="reference model damping, roll"/>
      <define name="REF_MAX_P" value="5.0" unit="rad/s" description="reference model rate limit, roll"/>
      <define name="REF_MAX_PDOT" value="50.0" unit="rad/s^2" description="reference model acceleration limit, roll"/>
      <define name="REF_OMEGA_Q" value="10.0" unit="rad/s" description="reference model natural frequency, pitch"/>
      <define name="REF_ZETA_Q" value="0.9" description="reference model damping, pitch"/>
      <define name="REF_MAX_Q" value="5.0" unit="rad/s" description="reference model rate limit, pitch"/>
      <define name="REF_MAX_QDOT" value="50.0" unit="rad/s^2" description="reference model acceleration limit, pitch"/>
      <define name="REF_OMEGA_R" value="5.0" unit="rad/s" description="reference model natural frequency, yaw"/>
      <define name="REF_ZETA_R" value="0.9" description="reference model damping, yaw"/>
      <define name="REF_MAX_R" value="3.0" unit="rad/s" description="reference model rate limit, yaw"/>
      <define name="REF_MAX_RDOT" value="20.0" unit="rad/s^2" description="reference model acceleration limit, yaw"/>
    </section>
  </doc>
  <settings target="ap|nps">
    <dl_settings>
      <dl_settings name="SMC law">
        <dl_setting var="stabilization_smc.ctrl.cfg.law" min="0" max="8" step="1" shortname="law" module="stabilization/stabilization_attitude_smc" handler="set_law" param="STABILIZATION_SMC_LAW" persistent="true" values="SMC|NTSMC|SVNTSMC|SVNTSMC_FA|NTSMC_DOB|SVNTSMC_DOB|SMC_DOB|ISMC|INTSMC"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.sw" min="0" max="1" step="1" shortname="switch" module="stabilization/stabilization_attitude_smc" handler="set_switch" param="STABILIZATION_SMC_SWITCH" persistent="true" values="SIGN|TANH"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.phi_bl" min="0.01" max="10" step="0.01" shortname="phi_bl" module="stabilization/stabilization_attitude_smc" handler="set_phi_bl" param="STABILIZATION_SMC_PHI_BL" persistent="true"/>
        <dl_setting var="stabilization_smc.use_ref" min="0" max="1" step="1" shortname="use_ref" module="stabilization/stabilization_attitude_smc" handler="set_use_ref" param="STABILIZATION_SMC_USE_REF" persistent="true" values="OFF|ON" type="uint8"/>
      </dl_settings>
      <dl_settings name="SMC roll">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].xi" min="0.01" max="5" step="0.01" shortname="xi_phi" module="stabilization/stabilization_attitude_smc" handler="set_xi_phi" param="STABILIZATION_SMC_XI_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].mu" min="0.1" max="50" step="0.1" shortname="mu_phi" module="stabilization/stabilization_attitude_smc" handler="set_mu_phi" param="STABILIZATION_SMC_MU_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].lambda" min="0.1" max="50" step="0.1" shortname="lambda_phi" module="stabilization/stabilization_attitude_smc" handler="set_lambda_phi" param="STABILIZATION_SMC_LAMBDA_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].alpha" min="1" max="99" step="2" shortname="alpha_phi" module="stabilization/stabilization_attitude_smc" handler="set_alpha_phi" param="STABILIZATION_SMC_ALPHA_PHI" persistent="false" type="int32"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].beta" min="1" max="199" step="2" shortname="beta_phi" module="stabilization/stabilization_attitude_smc" handler="set_beta_phi" param="STABILIZATION_SMC_BETA_PHI" persistent="false" type="int32"/>
      </dl_settings>
      <dl_settings name="SMC pitch">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].xi" min="0.01" max="5" step="0.01" shortname="xi_theta" module="stabilization/stabilization_attitude_smc" handler="set_xi_theta" param="STABILIZATION_SMC_XI_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].mu" min="0.1" max="50" step="0.1" shortname="mu_theta" module="stabilization/stabilization_attitude_smc" handler="set_mu_theta" param="STABILIZATION_SMC_MU_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].lambda" min="0.1" max="50" step="0.1" shortname="lambda_theta" module="stabilization/stabilization_attitude_smc" handler="set_lambda_theta" param="STABILIZATION_SMC_LAMBDA_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].alpha" min="1" max="99" step="2" shortname="alpha_theta" module="stabilization/stabilization_attitude_smc" handler="set_alpha_theta" param="STABILIZATION_SMC_ALPHA_THETA" persistent="false" type="int32"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].beta" min="1" max="199" step="2" shortname="beta_theta" module="stabilization/stabilization_attitude_smc" handler="set_beta_theta" param="STABILIZATION_SMC_BETA_THETA" persistent="false" type="int32"/>
      </dl_settings>
      <dl_settings name="SMC yaw">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].xi" min="0.01" max="5" step="0.01" shortname="xi_psi" module="stabilization/stabilization_attitude_smc" handler="set_xi_psi" param="STABILIZATION_SMC_XI_PSI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].mu" min="0.1" max="50" step="0.1" shortname="mu_psi" module="stabilization/stabilization_attitude_smc" handler="set_mu_psi" param="STABILIZATION_SMC_MU_PSI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].lambda" min="0.1" max="50" step="0.1" shortname="lambda_psi" module="stabilization/stabilization_attitude_smc" handler="set_lambda_psi" param="STABILIZATION_SMC_LAMBDA_PSI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].alpha" min="1" max="99" step="2" shortname="alpha_psi" module="stabilization/stabilization_attitude_smc" handler="set_alpha_psi" param="STABILIZATION_SMC_ALPHA_PSI" persistent="false" type="int32"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].beta" min="1" max="199" step="2" shortname="beta_psi" module="stabilization/stabilization_attitude_smc" handler="set_beta_psi" param="STABILIZATION_SMC_BETA_PSI" persistent="false" type="int32"/>
      </dl_settings>
      <dl_settings name="SMC observer">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].dob_L" min="0.5" max="900" step="0.5" shortname="dob_L_phi" module="stabilization/stabilization_attitude_smc" handler="set_dob_L_phi" param="STABILIZATION_SMC_DOB_L_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].dob_L" min="0.5" max="900" step="0.5" shortname="dob_L_theta" module="stabilization/stabilization_attitude_smc" handler="set_dob_L_theta" param="STABILIZATION_SMC_DOB_L_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].dob_L" min="0.5" max="900" step="0.5" shortname="dob_L_psi" module="stabilization/stabilization_attitude_smc" handler="set_dob_L_psi" param="STABILIZATION_SMC_DOB_L_PSI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].dob_tau" min="0" max="1" step="0.001" shortname="dob_tau_phi" module="stabilization/stabilization_attitude_smc" handler="set_dob_tau_phi" param="STABILIZATION_SMC_DOB_TAU_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].dob_tau" min="0" max="1" step="0.001" shortname="dob_tau_theta" module="stabilization/stabilization_attitude_smc" handler="set_dob_tau_theta" param="STABILIZATION_SMC_DOB_TAU_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].dob_tau" min="0" max="1" step="0.001" shortname="dob_tau_psi" module="stabilization/stabilization_attitude_smc" handler="set_dob_tau_psi" param="STABILIZATION_SMC_DOB_TAU_PSI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[0].dob_max" min="0.5" max="1000" step="0.5" shortname="dob_max_phi" module="stabilization/stabilization_attitude_smc" handler="set_dob_max_phi" param="STABILIZATION_SMC_DOB_MAX_PHI" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[1].dob_max" min="0.5" max="1000" step="0.5" shortname="dob_max_theta" module="stabilization/stabilization_attitude_smc" handler="set_dob_max_theta" param="STABILIZATION_SMC_DOB_MAX_THETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.axis[2].dob_max" min="0.5" max="1000" step="0.5" shortname="dob_max_psi" module="stabilization/stabilization_attitude_smc" handler="set_dob_max_psi" param="STABILIZATION_SMC_DOB_MAX_PSI" persistent="true"/>
      </dl_settings>
      <dl_settings name="SMC incremental">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.incr_wn" min="0.265482" max="500.265482" step="0.1" shortname="incr_wn" module="stabilization/stabilization_attitude_smc" handler="set_incr_wn" param="STABILIZATION_SMC_INCR_WN" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.incr_zeta" min="0.00710678" max="9.90710678" step="0.01" shortname="incr_zeta" module="stabilization/stabilization_attitude_smc" handler="set_incr_zeta" param="STABILIZATION_SMC_INCR_ZETA" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.incr_act_tau" min="0" max="0.5" step="0.001" shortname="incr_act_tau" module="stabilization/stabilization_attitude_smc" handler="set_incr_act_tau" param="STABILIZATION_SMC_INCR_ACT_TAU" persistent="true"/>
      </dl_settings>
      <dl_settings name="SMC slope">
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.tau_f" min="0.05" max="10" step="0.05" shortname="tau_f" module="stabilization/stabilization_attitude_smc" handler="set_tau_f" param="STABILIZATION_SMC_TAU_F" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.f_min" min="0.01" max="1" step="0.01" shortname="f_min" module="stabilization/stabilization_attitude_smc" handler="set_f_min" param="STABILIZATION_SMC_F_MIN" persistent="true"/>
        <dl_setting var="stabilization_smc.ctrl.cfg.gains.f_max" min="1" max="50" step="0.1" shortname="f_max" module="stabilization/stabilization_attitude_smc" handler="set_f_max" param="STABILIZATION_SMC_F_MAX" persistent="true"/>
      </dl_settings>
    </dl_settings>
  </settings>
  <dep>
    <depends>stabilization_rotorcraft,@attitude_command</depends>
    <conflicts>stabilization_int_euler,stabilization_int_quat,stabilization_float_euler,stabilization_float_quat,stabilization_indi,stabilization_indi_simple,stabilization_heli_indi,stabilization_oneloop,stabilization_passthrough</conflicts>
    <provides>commands</provides>
  </dep>
  <header>
    <file name="stabilization_attitude_smc.h"/>
  </header>
  <init fun="stabilization_attitude_init()"/>
  <makefile target="ap|nps" firmware="rotorcraft">
    <!-- the law core (no Paparazzi header), the reference model, the glue -->
    <file name="smc_math.c"/>
    <file name="smc_fmath.c"/>
    <file name="smc_config.c"/>
    <file name="smc_slope.c"/>
    <file name="smc_dob.c"/>
    <file name="smc_incr.c"/>
    <file name="smc_surface.c"/>
    <file name="smc_inversion.c"/>
    <file name="smc_controller.c"/>
    <file name="smc_mixer.c"/>
    <file name="smc_ref_model.c"/>
    <!-- the identification manoeuvre (docs/TUNING.md section 1) -->
    <file name="smc_ident.c"/>
    <file name="stabilization_attitude_smc.c"/>
  </makefile>
</module>
