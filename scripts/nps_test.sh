#!/usr/bin/env bash
# NPS comparison flights of the free-flight airframe (make nps-test).
#
#   scripts/nps_test.sh [OUT_DIR]          (default out/nps)
#
# For every controller of NPS_LAWS (the SMC-family laws, by their enum
# smc_law names; default every law of the enum) and of NPS_STOCK (Paparazzi's
# stock int_quat and INDI), without and with wind + turbulence, one flight
# headless with the flight plan smc_nps_steps.xml (or FLIGHT_PLAN=path).
# One NPS build per controller (scripts/nps_builds.sh): every SMC-family law
# flies smc_ardrone2's simsitl (AIRFRAME=path: the user's airframe, built as
# smc_ardrone2_nps_own), the law and the wind set at run time by the module
# smc_nps_run; the stock controllers are built once each, when changed.
# Each flight is recorded by the simulator itself (SMC_NPS_RECORD, simulated
# clock) on its own Ivy bus, NPS_JOBS at once (default the number of cores),
# at --time_factor NPS_TIME_FACTOR (default 100, NPS's largest: the record
# is the same at any factor). tools/ppz/nps_summary.py writes
# OUT_DIR/summary.json, summary.md and the plots. Exit 1 when a flight of an
# SMC-family law crashes or a record is missing.
#
# NPS_SHORT=1: the CI version (every law without wind, the default law and
# the stock controllers with wind only where listed in NPS_SHORT_WIND).
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
[ -n "$PYTHON" ] || PYTHON=python3
. "$SRC/scripts/nps_builds.sh"
NPS_LAWS=${NPS_LAWS:-$(nps_law_names)}
NPS_STOCK=${NPS_STOCK:-int_quat indi_simple}
NPS_WIND=${NPS_WIND:-4}                 # m/s, from the west, with Milspec turbulence
NPS_TURBULENCE=${NPS_TURBULENCE:-3}     # Milspec severity of the wind case
NPS_TIME_FACTOR=${NPS_TIME_FACTOR:-100}
NPS_SIM_SECONDS=${NPS_SIM_SECONDS:-66}  # simulated time of one flight (steps end ~56 s)
NPS_SHORT=${NPS_SHORT:-}
NPS_SHORT_WIND=${NPS_SHORT_WIND:-smc_dob int_quat}
NPS_JOBS=${NPS_JOBS:-$(nproc)}
BASE_AIRFRAME=${AIRFRAME:-$SRC/conf/airframes/smc_ardrone2.xml}
[ -f "$BASE_AIRFRAME" ] || { echo "nps_test: AIRFRAME=$BASE_AIRFRAME: no such file" >&2; exit 1; }

variants=()   # name:controller:wind
for c in $NPS_LAWS $NPS_STOCK; do
  nps_is_stock "$c" || nps_law_number "$c" >/dev/null
  variants+=("smc_ardrone2_nps_${c}:${c}:0")
  if [ -z "$NPS_SHORT" ] || [[ " $NPS_SHORT_WIND " == *" $c "* ]]; then
    variants+=("smc_ardrone2_nps_${c}_wind:${c}:${NPS_WIND}")
  fi
done

own=""
[ -n "${AIRFRAME:-}${FLIGHT_PLAN:-}" ] && own=smc_ardrone2_nps_own
extra=""
for c in $NPS_STOCK; do extra+=" smc_ardrone2_nps_$c"; done
export PPZ_EXTRA_AIRCRAFTS="$own$extra"
. "$SRC/scripts/ppz_env.sh"
[ -x "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2/nps/simsitl" ] || {
  echo "nps_test: no NPS build of smc_ardrone2 in $PAPARAZZI_HOME: run make ppz-build first" >&2; exit 1; }

rm -rf "$OUT"
mkdir -p "$OUT/logs"
t0=$(date +%s)
if [ -n "$own" ]; then
  # the user's airframe and/or flight plan: its own build (the flight plan is compiled in)
  "$PYTHON" "$SRC/scripts/nps_variants.py" "$BASE_AIRFRAME" "$PAPARAZZI_HOME/conf/airframes" "$own:own:0"
  PPZ_TARGETS=nps "$SRC/scripts/ppz_build.sh" "$own" >"$OUT/logs/build_own.log" 2>&1 ||
    { tail -20 "$OUT/logs/build_own.log"; echo "nps_test: building $own failed" >&2; exit 1; }
fi
nps_build_stock "$BASE_AIRFRAME" "$OUT/logs/build.log" $NPS_STOCK
echo "nps_test: builds ready in $(( $(date +%s) - t0 )) s"

# refused VAR VALUE AIRCRAFT MESSAGE: a bad run-time setting stops simsitl
# with exit 2 and a message naming it (module smc_nps_run), before any flight
refused() {
  local out rc=0
  out=$(cd "$PAPARAZZI_HOME" && env "$1=$2" SMC_NPS_STOP_S=1 timeout 60 \
    "$PAPARAZZI_HOME/var/aircrafts/$3/nps/simsitl" --norc --nodisplay --ivy_bus 127.255.255.255:22999 2>&1) || rc=$?
  if [ "$rc" != 2 ] || [[ "$out" != *"$1='"*"$4"* ]]; then
    echo "nps_test: $1='$2' on $3: expected exit 2 and '$4', got exit $rc: $(echo "$out" | grep smc_nps_run)" >&2
    exit 1
  fi
  echo "nps_test: $1='$2' on $3 refused: $4"
}
refused SMC_NPS_SET "mu_phi=-1" smc_ardrone2 "refused by the SMC settings handler"
refused SMC_NPS_INDI "kp_p=1" smc_ardrone2 "this build has no INDI stabilization"
if [[ " $NPS_STOCK " == *" indi_simple "* ]]; then
  refused SMC_NPS_INDI "kp_p=3000" smc_ardrone2_nps_indi_simple "outside the setting's range"
  refused SMC_NPS_INDI "kd_q=0" smc_ardrone2_nps_indi_simple "outside the setting's range"
  refused SMC_NPS_INDI "kp=1" smc_ardrone2_nps_indi_simple "no such setting of this build's INDI (INDI-simple)"
  refused SMC_NPS_SET "law=6" smc_ardrone2_nps_indi_simple "this build has no SMC stabilization"
fi

# fly_one NAME CONTROLLER WIND SLOT: one flight, recorded by the simulator
fly_one() {
  local name=$1 c=$2 wind=$3 slot=$4 ac set=""
  ac=$(nps_build_name "$c")
  if ! nps_is_stock "$c"; then
    set="law=$(nps_law_number "$c")"
    [ -z "$own" ] || ac=$own
  fi
  local t1
  t1=$(date +%s)
  (cd "$PAPARAZZI_HOME" && SMC_NPS_SET="$set" SMC_NPS_WIND="$wind 4.712389 $NPS_TURBULENCE" \
     SMC_NPS_RECORD="$OUT/logs/$name.data" SMC_NPS_STOP_S="$NPS_SIM_SECONDS" \
     timeout $(( 3 * NPS_SIM_SECONDS + 60 )) "$PAPARAZZI_HOME/var/aircrafts/$ac/nps/simsitl" --norc --nodisplay \
     --ivy_bus "127.255.255.255:$((23000 + slot))" --time_factor "$NPS_TIME_FACTOR") \
     >"$OUT/logs/$name.nps.out" 2>&1 || echo "nps_test: $name: simsitl exit $?" >&2
  echo "nps_test: $name flown ($(( $(date +%s) - t1 )) s, $(wc -l <"$OUT/logs/$name.data" 2>/dev/null || echo 0) rows)"
}

t0=$(date +%s)
i=0
for v in "${variants[@]}"; do
  IFS=: read -r name c wind <<<"$v"
  while [ "$(jobs -rp | wc -l)" -ge "$NPS_JOBS" ]; do wait -n || true; done
  fly_one "$name" "$c" "$wind" "$i" &
  i=$((i + 1))
done
wait
echo "nps_test: ${#variants[@]} flights in $(( $(date +%s) - t0 )) s, $NPS_JOBS at once"
"$PYTHON" "$SRC/tools/ppz/nps_summary.py" "$OUT" "$NPS_LAWS" "${variants[@]}"
