<!DOCTYPE module SYSTEM "module.dtd">

<module name="smc_nps_run" dir="stabilization" task="core">
  <doc>
    <description>
      NPS only: configures one simulated flight at run time and records it
      from inside the simulator, so one build per controller flies a whole
      campaign and any number of flights run side by side (no UDP logger, no
      shared port). Read from the environment of simsitl at start:
      SMC_NPS_SET ("name=value,..." of the SMC settings of this module's
      GCS pages, e.g. "law=6,mu_phi=8"; ignored by a stock controller: an
      error there),
      SMC_NPS_INDI ("name=value,..." of Paparazzi's INDI-simple GCS settings
      kp_p, kd_p, ctl_eff_p (and _q, _r), g2, use_adaptive,
      max_yaw_rate_attitude, within their ranges, and the compile-time
      defines FILT_CUTOFF, FILT_CUTOFF_RDOT, ACT_FREQ_P, _Q, _R as
      filt_cutoff, ... where the airframe routes them through
      smc_nps_indi_define(); with Paparazzi's full INDI instead its GCS
      settings kp_p, kd_p (and _q, _r), use_adaptive, lim_yaw_spec_moment,
      act_freq (its ACT_FREQ, every rotor), g1_scale_p, _q, _r (factors of
      its effectiveness rows G1_ROLL, G1_PITCH, G1_YAW) and the routed defines
      filt_cutoff, estimation_filt_cutoff; an error in a build without INDI),
      SMC_NPS_WIND ("speed dir severity": m/s, rad, Milspec severity),
      SMC_NPS_GUST ("t0 duration extra": a step of extra m/s of wind),
      SMC_NPS_GYRO_NOISE (rad/s, standard deviation of every gyro axis),
      SMC_NPS_RECORD (file written at 64 Hz, one SMC_NPS_REC line per row in
      the .data format: the SMC_NPS_TRUTH fields and dhat) and
      SMC_NPS_STOP_S (simulated time at which simsitl closes the record and
      exits 0), SMC_NPS_STOP_TILT (rad: the same, early, once the true roll
      or pitch exceeds it: a crashed flight's record ends early). A malformed value stops simsitl with exit 2 and a message
      naming the variable and the value. Compiles to nothing on the real
      aircraft (the makefile section is for the nps target only).
    </description>
  </doc>
  <header>
    <file name="smc_nps_run.h"/>
  </header>
  <init fun="smc_nps_run_init()"/>
  <periodic fun="smc_nps_run_periodic()" freq="64" autorun="TRUE"/>
  <makefile target="nps">
    <file name="smc_nps_run.c"/>
  </makefile>
</module>
