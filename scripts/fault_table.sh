#!/bin/sh
# The measured fault table of docs/ROBUSTNESS.md section 3: every fault
# scenario of conf/sitl/ with every law, for one switching function.
# Per cell: worst roll/pitch/yaw error after the onset (t >= 3 s) / the same
# 3 s after the onset / bad-input ticks; for stale, missed, lag and delay (the
# step comes at 3 s, with the fault or under it) the first figure is the max
# roll instead; a run that loses the rig reads "lost at T s (reason)".
# lag, delay and vib are issue 23's (rotor lag 2x the models', one-sample
# sensor delay, 5 deg/s gyro vibration at the 68 Hz rotor harmonic).
#
# usage: scripts/fault_table.sh [BUILD [SWITCH]]   (defaults: build tanh)
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
SW=${2:-tanh}
SITL=$BUILD/sw/sitl/smc_sitl
if [ ! -x "$SITL" ]; then
  echo "fault_table.sh: $SITL not found: build first (make)" >&2
  exit 2
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
# Every registered law, in registry order (the list of a refused run.law).
LAWS=$("$SITL" --scenario /dev/null --set run.law=? 2>&1 | sed -n 's/.*(valid: \(.*\)).*/\1/p' | tr -d ',')
if [ -z "$LAWS" ]; then
  echo "fault_table.sh: no law list from $SITL" >&2
  exit 2
fi

echo "| fault ($SW) | $(echo $LAWS | sed 's/ / | /g') |"
echo "|---|$(for l in $LAWS; do printf -- '---:|'; done)"
for f in rotor gyro_step stale missed spike nan lag delay vib; do
  row="| $f"
  for law in $LAWS; do
    rc=0
    "$SITL" --scenario "conf/sitl/fault_$f.ini" --set run.law="$law" --set run.switch="$SW" \
      --out "$TMP/log.csv" --summary "$TMP/s.json" 2>"$TMP/err" || rc=$?
    if [ "$rc" -eq 2 ]; then cat "$TMP/err" >&2; exit 2; fi
    bad=$(sed -n 's/.*"bad_input_ticks": \([0-9]*\).*/\1/p' "$TMP/s.json")
    if [ "$rc" -eq 1 ]; then
      cell=$(sed -n 's/.*run diverged: \(.*\)/\1/p' "$TMP/err" | sed 's/ (log written up to there)//; s/^\(.*\) at t = \(.*\) s$/lost at \2 s (\1)/')
    else
      cell=$(awk -F, -v f="$f" -v bad="$bad" 'NR > 1 {
          for (a = 0; a < 3; a++) {
            e = $(2 + a) - $(8 + a); if (e < 0) e = -e; e *= 57.29577951308232
            if ($1 >= 3 && e > after) after = e
            if ($1 >= 6 && e > late) late = e
          }
          if ($2 * 57.29577951308232 > mphi) mphi = $2 * 57.29577951308232
        }
        END {
          step = (f == "stale" || f == "missed" || f == "lag" || f == "delay")
          first = step ? mphi : after
          fmt = (step && first >= 9.995) ? "%.1f / %.2f / %s" : "%.2f / %.2f / %s"
          printf fmt, first, late, bad
        }' "$TMP/log.csv")
    fi
    row="$row | $(printf '%s' "$cell" | sed 's/|/\\|/g')"
  done
  echo "$row |"
done
