#!/usr/bin/env bash
# NPS comparison flights of the free-flight airframe (make nps-test).
#
#   scripts/nps_test.sh [OUT_DIR]          (default out/nps)
#
# For every controller of NPS_LAWS (the SMC-family laws, by their enum
# smc_law names) and of NPS_STOCK (Paparazzi's stock int_quat and INDI),
# without and with wind + turbulence, an airframe variant of
# conf/airframes/smc_ardrone2.xml is written (scripts/nps_variants.py), built
# for NPS, and flown headless with the flight plan smc_nps_steps.xml
# (--norc --nodisplay, Ivy on loopback 127.255.255.255:2099, telemetry UDP to
# 127.0.0.1 only, --time_factor NPS_TIME_FACTOR). The telemetry is recorded
# into a Paparazzi .data log per flight (tools/ppz/udp_data_logger.py, with
# pprzlink's Python library); tools/ppz/nps_summary.py writes
# OUT_DIR/summary.json, summary.md and the plots. Exit 1 when a flight of an
# SMC-family law crashes or a log is missing.
#
# NPS_SHORT=1: the CI version (every law without wind, the default law and
# the stock controllers with wind only where listed in NPS_SHORT_WIND).
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
# the SMC-family laws flown: one list, a new law is one more name
NPS_LAWS=${NPS_LAWS:-smc ntsmc svntsmc svntsmc_fa smc_dob ntsmc_dob svntsmc_dob ismc intsmc}
NPS_STOCK=${NPS_STOCK:-int_quat indi_simple}
NPS_WIND=${NPS_WIND:-4}                 # m/s, from the west, with Milspec turbulence
NPS_TIME_FACTOR=${NPS_TIME_FACTOR:-4}
NPS_SIM_SECONDS=${NPS_SIM_SECONDS:-66}  # simulated time of one flight (steps end ~56 s)
NPS_SHORT=${NPS_SHORT:-}
NPS_SHORT_WIND=${NPS_SHORT_WIND:-smc_dob int_quat}
PYTHON=${PYTHON:-/usr/bin/python3}
[ -n "$PYTHON" ] || PYTHON=python3
IVY_BUS=127.255.255.255:2099

variants=()   # name:controller:wind
for c in $NPS_LAWS $NPS_STOCK; do
  variants+=("smc_ardrone2_nps_${c}:${c}:0")
  if [ -z "$NPS_SHORT" ] || [[ " $NPS_SHORT_WIND " == *" $c "* ]]; then
    variants+=("smc_ardrone2_nps_${c}_wind:${c}:${NPS_WIND}")
  fi
done
names=()
for v in "${variants[@]}"; do names+=("${v%%:*}"); done

export PPZ_EXTRA_AIRCRAFTS="${names[*]}"
. "$SRC/scripts/ppz_env.sh"
[ -x "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2/nps/simsitl" ] || {
  echo "nps_test: no NPS build of smc_ardrone2 in $PAPARAZZI_HOME: run make ppz-build first" >&2; exit 1; }

rm -rf "$OUT"
mkdir -p "$OUT/logs"
"$PYTHON" "$SRC/scripts/nps_variants.py" "$SRC/conf/airframes/smc_ardrone2.xml" \
  "$PAPARAZZI_HOME/conf/airframes" "${variants[@]}"
t0=$(date +%s)
PPZ_TARGETS=nps "$SRC/scripts/ppz_build.sh" "${names[@]}" >"$OUT/logs/build.log" 2>&1 ||
  { tail -20 "$OUT/logs/build.log"; echo "nps_test: building the variants failed" >&2; exit 1; }
echo "nps_test: ${#names[@]} NPS variants built in $(( $(date +%s) - t0 )) s"

# wall-time limit: three times what the time factor promises (the logger
# stops as soon as the aircraft's clock reaches NPS_SIM_SECONDS)
wall=$(awk -v s="$NPS_SIM_SECONDS" -v f="$NPS_TIME_FACTOR" 'BEGIN { printf "%.1f", 3 * s / f + 10 }')
sim_pid=""
cleanup() { [ -n "$sim_pid" ] && kill "$sim_pid" 2>/dev/null || true; }
trap cleanup EXIT
for v in "${variants[@]}"; do
  name=${v%%:*}
  sim="$PAPARAZZI_HOME/var/aircrafts/$name/nps/simsitl"
  t1=$(date +%s)
  "$PYTHON" "$SRC/tools/ppz/udp_data_logger.py" "$OUT/logs/$name.data" "$wall" \
    --sim-seconds "$NPS_SIM_SECONDS" 2>"$OUT/logs/$name.logger" &
  logger_pid=$!
  sleep 0.5
  (cd "$PAPARAZZI_HOME" && exec "$sim" --norc --nodisplay --ivy_bus "$IVY_BUS" \
      --time_factor "$NPS_TIME_FACTOR") >"$OUT/logs/$name.nps.out" 2>&1 &
  sim_pid=$!
  wait "$logger_pid" || true
  kill "$sim_pid" 2>/dev/null || true
  wait "$sim_pid" 2>/dev/null || true
  sim_pid=""
  echo "nps_test: $name flown ($(( $(date +%s) - t1 )) s, $(tail -1 "$OUT/logs/$name.logger" | sed 's/^udp_data_logger: //'))"
done
"$PYTHON" "$SRC/tools/ppz/nps_summary.py" "$OUT" "$NPS_LAWS" "${variants[@]}"
