<!DOCTYPE module SYSTEM "module.dtd">

<module name="stabilization_smc_ident" dir="stabilization" task="control">
  <doc>
    <description>
      The identification manoeuvre of the SMC attitude stabilization
      (docs/TUNING.md section 1): per axis in turn, a pseudo-random binary
      torque sequence (7-bit maximal-length PRBS, +-AMP_* N m, BIT_TICKS
      control ticks per bit, BITS bits) added to the law's torques while it
      holds attitude, with a rest of REST_TICKS before each axis and after
      the last. It aborts to plain hold when |phi|, |theta| or |psi - psi at
      start| exceeds ANGLE_MAX, a body rate exceeds RATE_MAX, or a
      measurement is not finite, and stops when the laws are held (on ground).
      Start it from a flight plan (call stabilization_smc_ident_start()) or
      the GCS setting "ident" (1 start, 0 stop). Telemetry: SMC_IDENT
      (conf/messages/smc_messages.xml): per control tick the excitation,
      commanded and realised torques, rates and attitude, the input of
      tools/smc_identify.py. In NPS, the environment variable
      SMC_NPS_IDENT_RECORD names a file the simulator writes every control
      tick into (SMC_IDENT and the JSBSim truth, smc_nps_ident_rec.c): no
      tick lost to the telemetry link. Needs stabilization_smc (which calls it each
      tick when USE_STABILIZATION_SMC_IDENT is set, as this module does) and,
      for the realised torques, smc_motor_mixing.
    </description>
    <section name="STABILIZATION_SMC_IDENT" prefix="STABILIZATION_SMC_IDENT_">
      <define name="AMP_PHI" value="0.01" unit="N m" description="PRBS torque amplitude, roll, in [0, 1] (0 skips the axis)"/>
      <define name="AMP_THETA" value="0.01" unit="N m" description="PRBS torque amplitude, pitch, in [0, 1]"/>
      <define name="AMP_PSI" value="0.01" unit="N m" description="PRBS torque amplitude, yaw, in [0, 1]"/>
      <define name="BIT_TICKS" value="5" unit="ticks" description="control ticks per PRBS bit, 1..1000"/>
      <define name="BITS" value="127" description="PRBS bits per axis, 1..508 (127 = one period)"/>
      <define name="REST_TICKS" value="250" unit="ticks" description="plain hold before each axis and after the last, 0..10000"/>
      <define name="ANGLE_MAX" value="0.35" unit="rad" description="abort bound on |phi|, |theta|, |psi - psi at start|, (0, 1.2]"/>
      <define name="RATE_MAX" value="3.5" unit="rad/s" description="abort bound on |p|, |q|, |r|, (0, 20]"/>
    </section>
  </doc>
  <settings target="ap|nps">
    <dl_settings>
      <dl_settings name="SMC ident">
        <dl_setting var="stabilization_smc_ident.run" min="0" max="1" step="1" shortname="ident" module="stabilization/stabilization_smc_ident" handler="set_run" values="STOP|START" type="uint8"/>
        <dl_setting var="stabilization_smc_ident.amp[0]" min="0" max="1" step="0.001" shortname="ident_amp_phi" module="stabilization/stabilization_smc_ident" handler="set_amp_phi" param="STABILIZATION_SMC_IDENT_AMP_PHI"/>
        <dl_setting var="stabilization_smc_ident.amp[1]" min="0" max="1" step="0.001" shortname="ident_amp_theta" module="stabilization/stabilization_smc_ident" handler="set_amp_theta" param="STABILIZATION_SMC_IDENT_AMP_THETA"/>
        <dl_setting var="stabilization_smc_ident.amp[2]" min="0" max="1" step="0.001" shortname="ident_amp_psi" module="stabilization/stabilization_smc_ident" handler="set_amp_psi" param="STABILIZATION_SMC_IDENT_AMP_PSI"/>
      </dl_settings>
    </dl_settings>
  </settings>
  <dep>
    <depends>stabilization_smc</depends>
  </dep>
  <header>
    <file name="stabilization_smc_ident.h"/>
  </header>
  <init fun="stabilization_smc_ident_init()"/>
  <makefile target="ap|nps" firmware="rotorcraft">
    <define name="USE_STABILIZATION_SMC_IDENT" value="1"/>
    <file name="stabilization_smc_ident.c"/>
  </makefile>
  <makefile target="nps" firmware="rotorcraft">
    <file name="smc_nps_ident_rec.c"/>
  </makefile>
</module>
