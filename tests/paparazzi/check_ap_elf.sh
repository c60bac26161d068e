#!/bin/sh
# The firmware make ppz-build produced links the SMC modules, not the stock
# controller and mixer: for each example airframe, ap.elf (ARM) defines
# smc_step, smc_mixer_run, smc_motor_mixing_run, the SMC glue's
# stabilization_attitude_run (with its stabilization_attitude_smc_laws_active)
# and actuators_pprz, and has no motor_mixing_run and no stock attitude
# controller; the NPS simsitl likewise.
#   check_ap_elf.sh REPO_ROOT
# Skipped (77) when no ppz-build output exists (build-ppz/paparazzi, or
# $PAPARAZZI_HOME/var/aircrafts).
set -u
R=$1
PH=$R/build-ppz/paparazzi
if [ -n "${PAPARAZZI_HOME:-}" ] && [ -d "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2" ]; then
  PH=$PAPARAZZI_HOME
fi
if [ ! -f "$PH/var/aircrafts/smc_ardrone2/ap/ap.elf" ]; then
  echo "SKIP: no $PH/var/aircrafts/smc_ardrone2/ap/ap.elf (run make ppz-build)"
  exit 77
fi
NM=nm
command -v arm-linux-gnueabi-nm >/dev/null 2>&1 && NM=arm-linux-gnueabi-nm
status=0
n=0
check() { # file nm-tool
  syms=$($2 "$1" 2>/dev/null) || { echo "FAIL: $2 cannot read $1"; status=1; return; }
  for s in smc_step smc_mixer_run smc_motor_mixing_run stabilization_attitude_run \
           stabilization_attitude_smc_laws_active; do
    if ! echo "$syms" | grep -q " T $s\$"; then
      echo "FAIL: $1 does not define $s"; status=1
    fi
    n=$((n + 1))
  done
  if ! echo "$syms" | grep -q " [BbDd] actuators_pprz\$"; then
    echo "FAIL: $1 has no actuators_pprz"; status=1
  fi
  # the stock mixer, int_quat (its reference model) and INDI
  for s in motor_mixing_run attitude_ref_quat_int_init stabilization_indi_init; do
    if echo "$syms" | grep -q " T $s\$"; then
      echo "FAIL: $1 links the stock $s"; status=1
    fi
    n=$((n + 1))
  done
}
for ac in smc_ardrone2 smc_testbed_ardrone2; do
  elf=$PH/var/aircrafts/$ac/ap/ap.elf
  if [ ! -f "$elf" ]; then
    echo "FAIL: $elf missing"; status=1; continue
  fi
  file "$elf" 2>/dev/null | grep -q "ARM" || { echo "FAIL: $elf is not an ARM executable"; status=1; }
  check "$elf" "$NM"
  echo "$ac: ap.elf $(wc -c < "$elf") bytes"
  sim=$PH/var/aircrafts/$ac/nps/simsitl
  if [ -f "$sim" ]; then
    check "$sim" nm
  else
    echo "note: no $sim (built with PPZ_TARGETS=ap)"
  fi
done
[ $status -eq 0 ] && echo "OK: $n symbol checks"
exit $status
