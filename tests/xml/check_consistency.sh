#!/bin/sh
# Cross-checks between the module XML, the airframe and the C sources that
# no DTD can see:
#  1. every dl_settings handler of stabilization_smc.xml is declared in the
#     glue header as stabilization_attitude_smc_<handler>(float), or is the
#     handler the glue's X-macro declares for a row of smc_params.def
#     (set_NAME, or set_NAME_phi/_theta/_psi for an AXIS row);
#  2. every airframe define with a default in smc_airframe_defaults.h is
#     documented in the <doc> of one of the two module XML files;
#  3. every define of the example airframes' STABILIZATION_SMC_ and
#     SMC_MOTOR_MIXING_ sections is one the code reads (a typo there would
#     otherwise be silently replaced by its default);
#  4. the module compiles every source of smc_core (the CMake list), and
#     scripts/install_paparazzi.sh ships every header and X-macro table
#     (.def) those sources, the glue and the mixer module include (one
#     missing there breaks only a real Paparazzi build, long after the host
#     build passed).
#   check_consistency.sh REPO_ROOT
set -u
R=$1
MOD=$R/conf/modules/stabilization_smc.xml
MIX=$R/conf/modules/smc_motor_mixing.xml
HDR=$R/sw/airborne/modules/stabilization/stabilization_attitude_smc.h
DEF="$R/sw/airborne/modules/stabilization/smc_airframe_defaults.h $R/sw/airborne/modules/stabilization/smc_params_airframe.h"
PARAMS=$R/sw/airborne/modules/stabilization/smc_params.def
AFS="$R/conf/airframes/smc_testbed_ardrone2.xml $R/conf/airframes/smc_ardrone2.xml"
status=0

handlers=$(grep -o 'handler="[a-z_0-9]*"' "$MOD" | sed 's/handler="\(.*\)"/\1/' | sort -u)
table_handlers=$(sed -n 's/^SMC_PARAM(\([a-zA-Z_0-9]*\), [A-Z_0-9]*, \(AXIS\|ONE\),.*/\1 \2/p' "$PARAMS" |
  while read -r name axes; do
    if [ "$axes" = AXIS ]; then echo "set_${name}_phi set_${name}_theta set_${name}_psi"; else echo "set_$name"; fi
  done)
nh=0
for h in $handlers; do
  nh=$((nh + 1))
  case " $(echo $table_handlers) " in *" $h "*) continue ;; esac
  if ! grep -q "void stabilization_attitude_smc_$h(float" "$HDR"; then
    echo "FAIL: handler $h of $MOD has no stabilization_attitude_smc_$h(float) in $HDR"
    status=1
  fi
done
echo "$nh settings handlers checked"

nd=0
for d in $(grep -ho '^#ifndef \(STABILIZATION_SMC\|SMC_MOTOR_MIXING\)_[A-Z_0-9]*' $DEF | sed 's/#ifndef //'); do
  nd=$((nd + 1))
  case $d in
    STABILIZATION_SMC_*) short=${d#STABILIZATION_SMC_}; files="$MOD" ;;
    SMC_MOTOR_MIXING_*) short=${d#SMC_MOTOR_MIXING_}; files="$MIX" ;;
  esac
  if ! grep -q "<define name=\"$short\"" $files; then
    echo "FAIL: airframe define $d (default in $DEF) is not documented in $files"
    status=1
  fi
done
echo "$nd airframe defines checked for documentation"

na=0
for AF in $AFS; do
for prefix in STABILIZATION_SMC_ SMC_MOTOR_MIXING_; do
  names=$(sed -n "/<section name=\"${prefix%_}\"/,/<\/section>/p" "$AF" | grep -o '<define name="[A-Z_0-9]*"' | sed 's/<define name="\(.*\)"/\1/')
  for n in $names; do
    na=$((na + 1))
    if ! grep -q "^#ifndef $prefix$n\$" $DEF; then
      echo "FAIL: $AF defines $prefix$n, which no code reads (typo?)"
      status=1
    fi
  done
done
done
echo "$na example-airframe defines checked against the code"

STAB=$R/sw/airborne/modules/stabilization
INST=$R/scripts/install_paparazzi.sh
nc=0
for c in $(sed -n '/^add_library(smc_core STATIC/,/^)/{s/^ *\(smc_[a-z_]*\.c\)$/\1/p}' "$STAB/CMakeLists.txt"); do
  nc=$((nc + 1))
  if ! grep -q "<file name=\"$c\"/>" "$MOD"; then
    echo "FAIL: smc_core source $c (sw/airborne/modules/stabilization/CMakeLists.txt) is not compiled by $MOD"
    status=1
  fi
done
[ "$nc" -gt 0 ] || { echo "FAIL: no smc_core sources found in $STAB/CMakeLists.txt"; status=1; }
ni=0
for h in $(cat "$STAB"/*.c "$STAB"/*.h "$R"/sw/airborne/modules/actuators/smc_*.[ch] |
           sed -n 's/^#include "\(modules\/[a-z]*\/\)\{0,1\}\(smc_[a-z_]*\.[a-z]*\)".*/\2/p' | sort -u); do
  ni=$((ni + 1))
  if ! grep -q "/$h\$" "$INST"; then
    echo "FAIL: $h (header or X-macro table) is included by the flight code but not installed by $INST"
    status=1
  fi
done
echo "$nc smc_core sources and $ni included headers checked against the module and the installer"
exit $status
