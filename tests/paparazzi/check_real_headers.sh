#!/bin/sh
# Compile the SMC stabilization and SMC motor-mixing modules against the real
# Paparazzi headers of $PAPARAZZI_HOME (syntax only: there is no generated
# build tree), with the include paths a rotorcraft build uses.
#   check_real_headers.sh CC REPO_ROOT STANDIN_DIR
# Exit 0 ok, 1 a compile failed, 77 skipped (PAPARAZZI_HOME is not a full tree).
set -u
CC=$1
REPO=$2
STANDIN=$3
PH=${PAPARAZZI_HOME:-$REPO/../shared/paparazzi}
if [ ! -f "$PH/sw/airborne/firmwares/rotorcraft/stabilization.h" ] || \
   [ ! -f "$PH/sw/airborne/firmwares/rotorcraft/stabilization/stabilization_attitude.h" ] || \
   [ ! -f "$PH/sw/include/std.h" ]; then
  echo "SKIP: PAPARAZZI_HOME=$PH is not a full Paparazzi tree (no sw/airborne/firmwares/rotorcraft/stabilization.h); set PAPARAZZI_HOME to a Paparazzi checkout to run this check"
  exit 77
fi
INC="-I$STANDIN -I$REPO/sw/airborne -I$PH/sw/airborne -I$PH/sw/include -I$PH/sw/airborne/firmwares/rotorcraft -I$PH/sw/airborne/arch/linux"
# pprzlink's generated headers exist only in a built tree (`make` runs
# `make -C sw/ext/pprzlink pymessages MESSAGES_INSTALL=$PAPARAZZI_HOME/var`:
# var/include/pprzlink/messages.h + telemetry/<MSG>.h, and pprzlink's C
# library headers copied next to them). Then the telemetry code is compiled
# too, with the defines of conf/modules/datalink_common.xml and the one
# include path a real build has for them (-I$PAPARAZZI_HOME/var/include);
# generated/periodic_telemetry.h and generated/modules.h come from STANDIN.
PL=$PH/var/include/pprzlink
TELEM=""
status=0
if [ -f "$PL/messages.h" ]; then
  TELEM="-DPERIODIC_TELEMETRY=1 -DDOWNLINK=1 -I$PH/var/include"
  echo "pprzlink headers found: telemetry code included"
  # the test shim's senders and ids must be the generated ones: same
  # argument types *and names, in order* (the shim records the fields by
  # position, so a swapped pair of floats would otherwise go unnoticed)
  SHIM_TM=$(dirname "$STANDIN")/shim/modules/datalink/telemetry.h
  sig() { # file message: "void pprz_msg_send_MSG(...)", blanks and leading _ of names dropped
    tr '\n' ' ' < "$1" | sed -n "s/.*\(void pprz_msg_send_$2([^)]*)\).*/\1/p" | \
      sed -e 's/[[:space:]][[:space:]]*/ /g' -e 's/( /(/' -e 's/\*_/*/g'
  }
  msgid() { sed -n "s/^#define PPRZ_MSG_ID_$2 \([0-9][0-9]*\).*/\1/p" "$1" | head -n 1; }
  for msg in SMC_ATTITUDE SMC_MIXER SMC_IDENT MOTOR_MIXING STAB_ATTITUDE; do
    real=$(sig "$PL/telemetry/$msg.h" "$msg")
    shim=$(sig "$SHIM_TM" "$msg")
    if [ -z "$real" ] || [ "$real" != "$shim" ]; then
      echo "FAIL: shim sender of $msg differs from the generated pprzlink one:"
      echo "  real: $real"
      echo "  shim: $shim"
      status=1
    fi
    real=$(msgid "$PL/telemetry/$msg.h" "$msg")
    shim=$(msgid "$SHIM_TM" "$msg")
    if [ -z "$real" ] || [ "$real" != "$shim" ]; then
      echo "FAIL: PPRZ_MSG_ID_$msg: generated $real, shim $shim"
      status=1
    fi
  done
  [ $status -eq 0 ] && echo "OK: shim telemetry senders = generated pprzlink (4 prototypes, 4 ids)"
fi
for defs in "-DUSE_SMC_MOTOR_MIXING=1" \
            "-DUSE_SMC_MOTOR_MIXING=1 -DSTABILIZATION_SMC_TESTBED=0 -DSTABILIZATION_SMC_USE_REF=0" \
            "-DUSE_SMC_MOTOR_MIXING=1 -DUSE_STABILIZATION_SMC_IDENT=1" \
            ""; do
  for src in sw/airborne/modules/stabilization/stabilization_attitude_smc.c \
             sw/airborne/modules/stabilization/smc_ref_model.c \
             sw/airborne/modules/stabilization/stabilization_smc_ident.c \
             sw/airborne/modules/actuators/smc_motor_mixing.c \
             sw/airborne/modules/stabilization/smc_controller.c \
             sw/airborne/modules/stabilization/smc_mixer.c; do
    # shellcheck disable=SC2086
    if ! "$CC" -fsyntax-only -std=gnu99 -Wall -Wextra -Werror $defs $TELEM $INC "$REPO/$src"; then
      echo "FAIL: $src ($defs) against $PH"
      status=1
    fi
  done
done
# struct layouts: the shim against the real headers (needs a runnable CC)
T=$(mktemp -d "${TMPDIR:-/tmp}/smc_layout.XXXXXX")
SHIM=$(dirname "$STANDIN")/shim
# shellcheck disable=SC2086
if "$CC" -std=gnu99 -I"$SHIM" -o "$T/shim" "$STANDIN/layout_probe.c" 2>"$T/err" && \
   "$CC" -std=gnu99 $INC -o "$T/real" "$STANDIN/layout_probe.c" -lm 2>>"$T/err" && \
   "$T/shim" > "$T/shim.txt" 2>/dev/null && "$T/real" > "$T/real.txt" 2>/dev/null; then
  if cmp -s "$T/shim.txt" "$T/real.txt"; then
    echo "OK: shim struct layouts = real ($(wc -l < "$T/real.txt") sizes/offsets)"
  else
    echo "FAIL: the test shim's struct layouts differ from the real headers:"
    diff "$T/shim.txt" "$T/real.txt"
    status=1
  fi
else
  echo "note: layout probe not run (compiler cannot build and run host programs here):"
  cat "$T/err"
fi
rm -rf "$T"
[ $status -eq 0 ] && echo "OK: both modules compile against the Paparazzi headers of $PH"
exit $status
