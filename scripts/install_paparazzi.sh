#!/bin/sh
# Install the SMC attitude modules into a Paparazzi tree.
#
#   scripts/install_paparazzi.sh [--dry-run] PAPARAZZI_HOME
#   make install PAPARAZZI_HOME=/path/to/paparazzi
#
# Copies, at the matching paths of the Paparazzi tree:
#   sw/airborne/modules/stabilization/  the law core (smc_*.c/h), the
#       reference model, the stabilization glue and the airframe defaults
#   sw/airborne/modules/actuators/      the SMC motor-mixing module
#   conf/modules/                       stabilization_smc.xml, smc_motor_mixing.xml
#   conf/modules/                       smc_nps_truth.xml (NPS-only truth telemetry)
#   conf/modules/                       stabilization_smc_ident.xml (identification manoeuvre)
#   conf/modules/                       smc_nps_run.xml (NPS-only run-time setup and record)
#   conf/airframes/                     smc_testbed_ardrone2.xml, smc_ardrone2.xml (examples)
#   conf/flight_plans/, conf/telemetry/ the NPS step flight plan, the telemetry file
# and merges conf/messages/smc_messages.xml (the modules' own messages) into
# conf/messages.xml, Paparazzi's custom messages file, when the tree has
# pprzlink's message definitions.
# Then add to an airframe: <module name="stabilization" type="smc"/> and
# <module name="smc_motor_mixing"/> (see docs/PAPARAZZI.md).
#
# Refuses (exit 2) when PAPARAZZI_HOME is not a Paparazzi tree. Existing
# files of the same name are replaced (each is listed).
set -eu

usage() {
  echo "usage: $0 [--dry-run] PAPARAZZI_HOME" >&2
  exit 2
}

DRY=0
if [ "${1:-}" = "--dry-run" ]; then
  DRY=1
  shift
fi
[ $# -eq 1 ] || usage
PH=$1

SRC=$(cd "$(dirname "$0")/.." && pwd)

if [ -z "$PH" ] || [ ! -d "$PH" ]; then
  echo "install_paparazzi: '$PH' is not a directory; give the root of a Paparazzi checkout (PAPARAZZI_HOME)" >&2
  exit 2
fi
PH=$(cd "$PH" && pwd)
missing=""
for marker in sw/airborne/firmwares/rotorcraft/stabilization.h \
              sw/airborne/firmwares/rotorcraft/stabilization/stabilization_attitude.h \
              sw/airborne/modules/actuators \
              conf/modules/module.dtd \
              conf/airframes/airframe.dtd; do
  [ -e "$PH/$marker" ] || missing="$missing $marker"
done
if [ -n "$missing" ]; then
  echo "install_paparazzi: $PH is not a Paparazzi tree (missing:$missing)." >&2
  echo "install_paparazzi: nothing installed. Point PAPARAZZI_HOME at a Paparazzi checkout (master since the 2024 stabilization rework)." >&2
  exit 2
fi
if [ "$SRC" = "$PH" ]; then
  echo "install_paparazzi: refusing to install the repository into itself" >&2
  exit 2
fi

FILES="
sw/airborne/modules/stabilization/smc_math.c
sw/airborne/modules/stabilization/smc_math.h
sw/airborne/modules/stabilization/smc_units.h
sw/airborne/modules/stabilization/smc_unroll.h
sw/airborne/modules/stabilization/smc_fmath.c
sw/airborne/modules/stabilization/smc_fmath.h
sw/airborne/modules/stabilization/smc_defaults.h
sw/airborne/modules/stabilization/smc_params.def
sw/airborne/modules/stabilization/smc_params_setup.def
sw/airborne/modules/stabilization/smc_params_ref.def
sw/airborne/modules/stabilization/smc_params_airframe.h
sw/airborne/modules/stabilization/smc_config.c
sw/airborne/modules/stabilization/smc_config.h
sw/airborne/modules/stabilization/smc_slope.c
sw/airborne/modules/stabilization/smc_slope.h
sw/airborne/modules/stabilization/smc_dob.c
sw/airborne/modules/stabilization/smc_dob.h
sw/airborne/modules/stabilization/smc_incr.c
sw/airborne/modules/stabilization/smc_incr.h
sw/airborne/modules/stabilization/smc_surface.c
sw/airborne/modules/stabilization/smc_surface.h
sw/airborne/modules/stabilization/smc_inversion.c
sw/airborne/modules/stabilization/smc_inversion.h
sw/airborne/modules/stabilization/smc_controller.c
sw/airborne/modules/stabilization/smc_controller.h
sw/airborne/modules/stabilization/smc_mixer.c
sw/airborne/modules/stabilization/smc_mixer.h
sw/airborne/modules/stabilization/smc_ref_model.c
sw/airborne/modules/stabilization/smc_ref_model.h
sw/airborne/modules/stabilization/smc_ident.c
sw/airborne/modules/stabilization/smc_ident.h
sw/airborne/modules/stabilization/stabilization_smc_ident.c
sw/airborne/modules/stabilization/stabilization_smc_ident.h
sw/airborne/modules/stabilization/smc_airframe_defaults.h
sw/airborne/modules/stabilization/stabilization_attitude_smc.c
sw/airborne/modules/stabilization/stabilization_attitude_smc.h
sw/airborne/modules/actuators/smc_motor_mixing.c
sw/airborne/modules/actuators/smc_motor_mixing.h
sw/airborne/modules/stabilization/smc_nps_truth.c
sw/airborne/modules/stabilization/smc_nps_truth.h
sw/airborne/modules/stabilization/smc_nps_run.c
sw/airborne/modules/stabilization/smc_nps_run.h
sw/airborne/modules/stabilization/smc_nps_ident_rec.c
sw/airborne/modules/stabilization/smc_nps_ident_rec.h
conf/modules/stabilization_smc.xml
conf/modules/smc_motor_mixing.xml
conf/modules/smc_nps_truth.xml
conf/modules/stabilization_smc_ident.xml
conf/modules/smc_nps_run.xml
conf/airframes/smc_testbed_ardrone2.xml
conf/airframes/smc_ardrone2.xml
conf/flight_plans/smc_nps_steps.xml
conf/flight_plans/smc_nps_identify.xml
conf/telemetry/smc_rotorcraft.xml
conf/telemetry/smc_ident.xml
"

# check everything first: install all or nothing
for f in $FILES; do
  if [ ! -f "$SRC/$f" ]; then
    echo "install_paparazzi: $SRC/$f is missing from the source tree; nothing installed" >&2
    exit 1
  fi
done

n=0
for f in $FILES; do
  dst="$PH/$f"
  if [ -e "$dst" ]; then
    if cmp -s "$SRC/$f" "$dst"; then
      what="same   "
    else
      what="replace"
    fi
  else
    what="new    "
  fi
  echo "$what $dst"
  # an identical file is left alone (its date too: no needless firmware rebuild)
  if [ $DRY -eq 0 ] && [ "$what" != "same   " ]; then
    mkdir -p "$(dirname "$dst")"
    cp "$SRC/$f" "$dst"
  fi
  n=$((n + 1))
done
# the modules' messages: conf/messages.xml (custom messages, used by
# Paparazzi's build instead of pprzlink's when it exists)
PPRZLINK_MSG=$PH/sw/ext/pprzlink/message_definitions/v1.0/messages.xml
if [ -f "$PPRZLINK_MSG" ]; then
  base=$PPRZLINK_MSG
  [ -f "$PH/conf/messages.xml" ] && base=$PH/conf/messages.xml
  echo "merge   $PH/conf/messages.xml (conf/messages/smc_messages.xml into $base)"
  if [ $DRY -eq 0 ]; then
    python3 "$SRC/scripts/merge_messages.py" "$SRC/conf/messages/smc_messages.xml" "$base" "$PH/conf/messages.xml" >/dev/null ||
      { echo "install_paparazzi: merging the messages into $PH/conf/messages.xml failed" >&2; exit 1; }
  fi
fi
if [ $DRY -eq 1 ]; then
  echo "dry run: $n files would be installed into $PH"
else
  echo "installed $n files into $PH"
  echo "airframe: <module name=\"stabilization\" type=\"smc\"/> and <module name=\"smc_motor_mixing\"/>; example conf/airframes/smc_testbed_ardrone2.xml"
fi
