#!/usr/bin/env bash
# NPS demonstration of the identification path (docs/TUNING.md section 1,
# make nps-identify). The vehicle NPS flies is the JSBSim model
# simple_ardrone2.xml with a first-order lag of NPS_IDENT_MOTOR_TAU s on
# every rotor and its CG offset by NPS_IDENT_CG ("x y" m, in the rotor
# plane): the campaign's model variant (tools/ppz/nps_campaign.py), in an
# NPS home of its own (scripts/nps_ident_variants.py home, which also writes
# the model's true values, truth.json).
#  1. The free-flight airframe with its model's inertias NPS_IDENT_WRONG
#     times the JSBSim model's (a new vehicle's guess) flies the manoeuvre
#     (flight plan smc_nps_identify.xml, module stabilization_smc_ident);
#     the simulator records every control tick (SMC_NPS_IDENT_RECORD,
#     smc_nps_ident_rec.c): no message lost to the telemetry link.
#  2. tools/smc_identify.py identifies model.json from that record.
#  3. tools/smc_design.py --model designs the airframe block from it, and
#     from truth.json the block of the true model (the same rule, the same
#     vehicle inputs, the same uncertainty budget).
#  4. Both airframes fly the step plan smc_nps_steps.xml on the same vehicle
#     (SMC_NPS_RECORD), and tools/ppz/nps_summary.py compares them;
#     NPS_IDENT_WITH_WRONG=1 also flies the steps with the wrong model and
#     the base gains, and the base gains with the true model.
#
#   scripts/nps_identify.sh [OUT_DIR]          (default out/nps_identify)
#
# Needs make ppz-build first. Prints the identified values against the
# truth (OUT_DIR/identify_error.txt) and the step table (OUT_DIR/summary.md).
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps_identify}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
WRONG=${NPS_IDENT_WRONG:-1.4}
MOTOR_TAU=${NPS_IDENT_MOTOR_TAU:-0.02}
read -r CG_X CG_Y <<<"${NPS_IDENT_CG:-0.01 0.005}"
GYRO_NOISE=${NPS_IDENT_GYRO_NOISE:-0.003}   # rad/s per axis (SMC_NPS_GYRO_NOISE)
NPS_TIME_FACTOR=${NPS_TIME_FACTOR:-100}
PYTHON=${PYTHON:-/usr/bin/python3}
export NPS_IDENT_PORT=${NPS_IDENT_PORT:-4272}  # telemetry UDP port of these flights (nobody listens)
IVY_BUS=127.255.255.255:${NPS_IDENT_IVY_PORT:-2172}
LAW=smc_dob
# the ardrone2's vehicle inputs of the design rule (conf/airframes/smc_ardrone2.xml),
# its control period and the gyro noise flown here, in deg/s
DESIGN_VEHICLE=(--m 0.4 --L 0.175 --kT 5.7e-6 --kM 5.7e-7 --T-min 0.05 --T-max 1.5569 --dt 0.001953125
  --gyro-noise "$(awk -v g="$GYRO_NOISE" 'BEGIN { printf "%.4g", g * 57.29578 }')" --att-noise 0.05)

FLY=smc_ardrone2_ident_fly        # wrong model, base gains + the manoeuvre
MODEL_AC=smc_ardrone2_ident_model # designed from the identified model, step plan
TRUE_AC=smc_ardrone2_ident_true   # designed from the true model, step plan
WRONG_AC=smc_ardrone2_ident_wrong # wrong model, base gains, step plan (NPS_IDENT_WITH_WRONG)
BASE_AC=smc_ardrone2_ident_base   # true model, base gains, step plan (NPS_IDENT_WITH_WRONG)
WITH_WRONG=${NPS_IDENT_WITH_WRONG:-}
STEPS=("$MODEL_AC" "$TRUE_AC")
[ -n "$WITH_WRONG" ] && STEPS+=("$WRONG_AC" "$BASE_AC")
export PPZ_EXTRA_AIRCRAFTS="$FLY ${STEPS[*]}"
. "$SRC/scripts/ppz_env.sh"
[ -x "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2/nps/simsitl" ] || {
  echo "nps_identify: no NPS build of smc_ardrone2 in $PAPARAZZI_HOME: run make ppz-build first" >&2; exit 1; }
AF="$PAPARAZZI_HOME/conf/airframes"
BASE="$SRC/conf/airframes/smc_ardrone2.xml"
rm -rf "$OUT"
mkdir -p "$OUT/logs"

die() { echo "nps_identify: $*" >&2; exit 1; }
# fly NAME SIM_SECONDS [VAR=VALUE...]: one headless NPS flight on the vehicle's
# home, recorded by the simulator into OUT/logs/NAME.data (sim clock)
fly() {
  local name=$1 secs=$2 rc=0
  shift 2
  env "$@" PAPARAZZI_HOME="$OUT/home" PAPARAZZI_SRC="$PAPARAZZI_HOME" SMC_NPS_RECORD="$OUT/logs/$name.data" \
    SMC_NPS_STOP_S="$secs" SMC_NPS_STOP_TILT=1.5 SMC_NPS_GYRO_NOISE="$GYRO_NOISE" \
    timeout $((secs * 3 + 120)) "$PAPARAZZI_HOME/var/aircrafts/$name/nps/simsitl" --norc --nodisplay \
    --ivy_bus "$IVY_BUS" --time_factor "$NPS_TIME_FACTOR" >"$OUT/logs/$name.nps.out" 2>&1 || rc=$?
  [ "$rc" -eq 0 ] || die "$name: simsitl exit $rc (log $OUT/logs/$name.nps.out)"
  echo "nps_identify: $name flown ($secs s simulated)"
}
build() {
  PPZ_TARGETS=nps "$SRC/scripts/ppz_build.sh" "$@" >>"$OUT/logs/build.log" 2>&1 ||
    { tail -20 "$OUT/logs/build.log"; die "building $* failed"; }
}
# design NAME MODEL_JSON: the airframe block of the rule for that model
design() {
  "$PYTHON" "$SRC/tools/smc_design.py" "${DESIGN_VEHICLE[@]}" --model "$2" --airframe-law "$LAW" \
    --format xml >"$OUT/$1.design.txt" || die "smc_design.py --model $2 failed"
  sed -n '/<section name="STABILIZATION_SMC"/,/<\/section>/p' "$OUT/$1.design.txt" >"$OUT/$1.block.xml"
}

# 0. the vehicle, and the manoeuvre on the wrong airframe
"$PYTHON" "$SRC/scripts/nps_ident_variants.py" home "$PAPARAZZI_HOME" "$OUT/home" \
  "$MOTOR_TAU" "$CG_X" "$CG_Y" "$OUT/truth.json"
"$PYTHON" "$SRC/scripts/nps_ident_variants.py" "$BASE" "$AF" "$FLY:wrong:$WRONG" "$WRONG_AC:wrong_steps:$WRONG" \
  "$BASE_AC:true"
build "$FLY" ${WITH_WRONG:+"$WRONG_AC" "$BASE_AC"}
fly "$FLY" 30 SMC_NPS_IDENT_RECORD="$OUT/logs/$FLY.ident.data"
# 1. identify from the simulator's record of every tick
"$PYTHON" "$SRC/tools/smc_identify.py" "$OUT/logs/$FLY.ident.data" --mass "$(
  "$PYTHON" -c 'import json,sys; print(json.load(open(sys.argv[1]))["mass"])' "$OUT/truth.json")" \
  --free-flight --out "$OUT/model.json" | tee "$OUT/identify.txt"
# 2. the airframes designed from the identified and from the true model
design model "$OUT/model.json"
design true "$OUT/truth.json"
"$PYTHON" "$SRC/scripts/nps_ident_variants.py" "$BASE" "$AF" "$MODEL_AC:design:$OUT/model.block.xml" \
  "$TRUE_AC:design:$OUT/true.block.xml"
build "$MODEL_AC" "$TRUE_AC"
# 3. the step plan
summ=()
for ac in "${STEPS[@]}"; do
  fly "$ac" 66
  summ+=("$ac:${ac#smc_ardrone2_ident_}:0")   # the table's first column: which airframe
done
"$PYTHON" "$SRC/tools/ppz/nps_summary.py" "$OUT" "" "${summ[@]}"
# 4. the figures: identified against true values, step errors identified / true
"$PYTHON" "$SRC/tools/nps_identify_report.py" "$OUT"
