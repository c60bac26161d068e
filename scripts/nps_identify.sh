#!/usr/bin/env bash
# NPS demonstration of the identification path (docs/TUNING.md section 1,
# make nps-identify): start from the free-flight airframe with its model's
# inertias NPS_IDENT_WRONG times the JSBSim model's (a new vehicle's guess),
# fly the identification manoeuvre (flight plan smc_nps_identify.xml,
# module stabilization_smc_ident, SMC_IDENT logged every tick), identify
# (tools/smc_identify.py), write the airframe with the identified model, and
# fly the step plan smc_nps_steps.xml with it and with the JSBSim model's
# true values (tools/ppz/nps_summary.py compares them; NPS_IDENT_WITH_WRONG=1
# also flies the steps with the wrong model).
#
#   scripts/nps_identify.sh [OUT_DIR]          (default out/nps_identify)
#
# Needs make ppz-build first. Gains, law and guidance are the base
# airframe's in every flight: only the controller's model differs.
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps_identify}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
WRONG=${NPS_IDENT_WRONG:-1.4}
NPS_TIME_FACTOR=${NPS_TIME_FACTOR:-4}
PYTHON=${PYTHON:-/usr/bin/python3}
PORT=${NPS_IDENT_PORT:-4272}     # telemetry UDP port of these flights (nps_ident_variants.py)
export NPS_IDENT_PORT=$PORT
IVY_BUS=127.255.255.255:${NPS_IDENT_IVY_PORT:-2172}
MASS=0.4   # MASS of conf/airframes/smc_ardrone2.xml (the JSBSim model's emptywt)

FLY=smc_ardrone2_ident_fly        # wrong model + the manoeuvre
WRONG_AC=smc_ardrone2_ident_wrong # wrong model, step plan
MODEL_AC=smc_ardrone2_ident_model # identified model, step plan
TRUE_AC=smc_ardrone2_ident_true   # the JSBSim model's values, step plan
WITH_WRONG=${NPS_IDENT_WITH_WRONG:-}
STEPS=("$MODEL_AC" "$TRUE_AC")
[ -n "$WITH_WRONG" ] && STEPS+=("$WRONG_AC")
export PPZ_EXTRA_AIRCRAFTS="$FLY ${STEPS[*]}"
. "$SRC/scripts/ppz_env.sh"
[ -x "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2/nps/simsitl" ] || {
  echo "nps_identify: no NPS build of smc_ardrone2 in $PAPARAZZI_HOME: run make ppz-build first" >&2; exit 1; }
AF="$PAPARAZZI_HOME/conf/airframes"
BASE="$SRC/conf/airframes/smc_ardrone2.xml"
rm -rf "$OUT"
mkdir -p "$OUT/logs"

sim_pid=""
cleanup() { [ -n "$sim_pid" ] && kill "$sim_pid" 2>/dev/null || true; }
trap cleanup EXIT
# fly NAME SIM_SECONDS: one headless NPS flight into OUT/logs/NAME.data
fly() {
  local name=$1 secs=$2 wall logger_pid
  wall=$(awk -v s="$secs" -v f="$NPS_TIME_FACTOR" 'BEGIN { printf "%.1f", 3 * s / f + 10 }')
  "$PYTHON" "$SRC/tools/ppz/udp_data_logger.py" "$OUT/logs/$name.data" "$wall" \
    --sim-seconds "$secs" --port "$PORT" 2>"$OUT/logs/$name.logger" &
  logger_pid=$!
  sleep 0.5
  (cd "$PAPARAZZI_HOME" && exec "$PAPARAZZI_HOME/var/aircrafts/$name/nps/simsitl" --norc --nodisplay \
      --ivy_bus "$IVY_BUS" --time_factor "$NPS_TIME_FACTOR") >"$OUT/logs/$name.nps.out" 2>&1 &
  sim_pid=$!
  wait "$logger_pid" || true
  kill "$sim_pid" 2>/dev/null || true
  wait "$sim_pid" 2>/dev/null || true
  sim_pid=""
  echo "nps_identify: $name flown ($(tail -1 "$OUT/logs/$name.logger" | sed 's/^udp_data_logger: //'))"
}
build() {
  PPZ_TARGETS=nps "$SRC/scripts/ppz_build.sh" "$@" >>"$OUT/logs/build.log" 2>&1 ||
    { tail -20 "$OUT/logs/build.log"; echo "nps_identify: building $* failed" >&2; exit 1; }
}

# 1. the manoeuvre on the wrong airframe
"$PYTHON" "$SRC/scripts/nps_ident_variants.py" "$BASE" "$AF" "$FLY:wrong:$WRONG" "$WRONG_AC:wrong_steps:$WRONG" \
  "$TRUE_AC:true"
build "$FLY" "$TRUE_AC" ${WITH_WRONG:+"$WRONG_AC"}
fly "$FLY" 30
# 2. identify from its telemetry
"$PYTHON" "$SRC/tools/smc_identify.py" "$OUT/logs/$FLY.data" --mass "$MASS" --out "$OUT/model.json" \
  | tee "$OUT/identify.txt"
# 3. the airframe with the identified model, and the three step flights
"$PYTHON" "$SRC/scripts/nps_ident_variants.py" "$BASE" "$AF" "$MODEL_AC:model:$OUT/model.json"
build "$MODEL_AC"
summ=()
for ac in "${STEPS[@]}"; do
  fly "$ac" 66
  summ+=("$ac:${ac#smc_ardrone2_ident_}-model:0")   # the table's first column: which model
done
"$PYTHON" "$SRC/tools/ppz/nps_summary.py" "$OUT" "" "${summ[@]}"
