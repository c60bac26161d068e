#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# smc_sitl against an independent reference simulation of the specs
# (ref_spec_sim.py, double precision, written from docs/spec/CONTROL_SPEC.md and
# docs/spec/SITL_INTERFACE.md alone): every law, both switching functions, all three
# axes, tilted spinning starts, setpoint steps that re-arm SVNTSMC and steps
# below the threshold that must not, clamped setpoints, yaw across +-pi,
# a controller model that differs from the plant, other gains and substeps.
#   test_ref_spec.sh SMC_SITL PYTHON OUT_DIR
set -u
SITL=$1
PY=$2
OUT=$3
HERE=$(dirname "$0")
fail=0
run() {
  "$PY" "$HERE/ref_spec_sim.py" "$SITL" "$OUT" "$@" || fail=1
}
MULTI="run.duration=6 init.phi=-12 init.theta=8 init.psi=170 init.phidot=30 init.thetadot=-20 init.psidot=40 ref.phi=step:10@1 ref.theta=sine:5@0.5 ref.psi=step:-170@2"
for law in smc ntsmc svntsmc svntsmc_fa ntsmc_dob svntsmc_dob smc_dob; do
  # shellcheck disable=SC2086
  run ${law}_tanh_multi run.law=$law run.switch=tanh $MULTI
  # shellcheck disable=SC2086
  run ${law}_sign_multi run.law=$law run.switch=sign $MULTI
  run ${law}_sign_step run.law=$law run.switch=sign run.duration=3 ref.phi=step:10@0 ref.theta=step:-8@0 ref.psi=step:20@0
  run ${law}_paper_step run.law=$law run.duration=8
done
run svntsmc_clamped run.law=svntsmc run.duration=4 ref.phi=step:80@0.5 ref.theta=step:-70@1 ref.psi=const:0
run ntsmc_clamped_sine run.law=ntsmc run.duration=4 ref.phi=sine:90@0.25 ref.theta=sine:70@0.4
run ntsmc_yaw_wrap run.law=ntsmc run.duration=4 init.psi=-179 ref.psi=const:179 ref.phi=const:0
run svntsmc_rearm run.law=svntsmc run.duration=4 ref.phi=sine:3@0.3 ref.theta=step:1.5@1 ref.psi=step:0.8@1 \
    init.phidot=10
run svntsmc_model_error run.law=svntsmc run.duration=4 plant.c=0.027 plant.Jxx=2.2e-3 plant.Jr=3e-5 \
    ctrl.c=0.03 ctrl.Jxx=1.8e-3 ctrl.Jr=1.85e-5 ref.theta=step:5@0.5 init.psidot=60
run smc_com_above_pivot run.law=smc run.duration=4 plant.c=-0.02 plant.Jr=0 run.substeps=1 \
    ref.theta=step:-10@0.2
run svntsmc_other_gains run.law=svntsmc run.duration=5 ctrl.alpha=7 ctrl.beta=9 ctrl.xi=0.8 ctrl.mu=3 \
    ctrl.lambda=3 ctrl.phi_bl=0.3 ctrl.tau_f=0.5 ctrl.f_min=0.2 ctrl.f_max=5 ctrl.arm_threshold=0.5 \
    init.phidot=-15 init.thetadot=25 ref.theta=step:-6@1.5 ref.psi=sine:30@0.2
# Jxx != Jyy: the yaw coupling (Jyy - Jxx) phidot thetadot and the pitch
# term (Jxx + m c^2 - Jzz) are not hidden by symmetric inertia
# shellcheck disable=SC2086
run ntsmc_asym_inertia run.law=ntsmc run.switch=tanh plant.Jxx=1.4e-3 plant.Jyy=2.6e-3 plant.Jzz=3.9e-3 $MULTI
# observer laws: a model error for the estimate to find, per-axis observer
# keys, no low-pass, an estimate clamp that binds, the losing CoM error
for law in ntsmc_dob svntsmc_dob smc_dob; do
  run ${law}_model_error run.law=$law run.duration=4 plant.c=0.02 plant.Jxx=2.2e-3 plant.Jr=3e-5 \
      ctrl.c=0.03 ctrl.Jxx=1.8e-3 ctrl.Jr=1.85e-5 ref.theta=step:5@0.5 init.psidot=60 \
      ctrl.dob_L_phi=60 ctrl.dob_L_theta=15 ctrl.dob_tau_psi=0 ctrl.dob_max_theta=3
done
run ntsmc_dob_no_filter_clamped run.law=ntsmc_dob run.duration=4 ctrl.dob_tau=0 ctrl.dob_L=200 \
    ctrl.dob_max=0.5 plant.c=0.015 ctrl.c=0.03 ref.theta=sine:5@0.5
run ntsmc_dob_holds_losing_com run.law=ntsmc_dob run.duration=4 plant.c=0.015 ctrl.c=0.03
# issue 23's sensor conditions: a one- and a three-sample delay, a gyro
# vibration at the rotor harmonic (and one above the Nyquist rate, aliased),
# a constant bias
run smc_delay1 run.law=smc run.duration=4 sensors.delay=1 ref.theta=step:5@0.5
run ntsmc_dob_delay3 run.law=ntsmc_dob run.duration=4 sensors.delay=3 plant.c=0.02 ctrl.c=0.03
run svntsmc_vibration run.law=svntsmc run.duration=4 sensors.vib_amp=5 sensors.vib_hz=68 sensors.vib_phase=40
run smc_dob_vib_aliased_bias run.law=smc_dob run.duration=4 sensors.vib_amp=3 sensors.vib_hz=430 \
    sensors.gyro_bias_p=2 sensors.gyro_bias_r=-1.5
# the CoM error that loses the rig (docs/ROBUSTNESS.md): both must diverge at the same tick
run ntsmc_diverges run.law=ntsmc run.duration=4 plant.c=0.015 ctrl.c=0.03
exit $fail
