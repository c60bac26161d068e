#!/bin/sh
# The Monte Carlo fault table of docs/ROBUSTNESS.md section 3 (issue 23):
# the four fault campaigns conf/sitl/mc_fault_{rotor,lag,gyro,delay}.ini and,
# as the reference without fault, conf/sitl/mc_paper.ini ("none": the fault
# draws have their own stream, so run i of every campaign flies the same
# plant, wind and noise: the campaigns are paired), every law, once with the paper's gains (observer defaults) and once per
# GAINS file with the [law.NAME] sections that file carries (default
# conf/sitl/mc_tuned.ini; any campaign file with [law.NAME] sections works,
# e.g. the tuner's). Per campaign and law: runs lost, median and p95 RMS
# roll error, p95 max roll error after 1 s, median chattering.
#
# usage: scripts/fault_mc.sh [BUILD [OUT [RUNS [GAINS ...]]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/fault_mc): OUT/<label>/<campaign>/{runs.csv,report.md,box_*.png},
#          OUT/<label>/table.md (every figure), OUT/<label>/compact.md (lost / RMS roll p95)
#   RUNS   runs per law (default 200)
#   GAINS  campaign files whose [law.*] sections give the laws their gains
# Environment: PYTHON (default /usr/bin/python3), MC_SEED (default 1),
# MC_JOBS (default: all cores), FAULT_MC_SETS (extra smc_mc arguments, e.g.
# "--set aero.cd_area=0.0025 --set aero.k_flap=0.0001" for the aero scale 0.1
# of docs/TUNING.md section 3).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/fault_mc}
RUNS=${3:-200}
[ $# -ge 3 ] && shift 3 || shift $#
[ $# -eq 0 ] && set -- conf/sitl/mc_tuned.ini
SEED=${MC_SEED:-1}
MC="$BUILD/sw/sitl/smc_mc"
if [ ! -x "$MC" ]; then
  echo "fault_mc.sh: $MC not found: build first (make)" >&2
  exit 2
fi
PYTHON=${PYTHON:-/usr/bin/python3}
export PYTHON
export SMC_MC="$MC" # fault_mc_table.py reads the runs columns from its --describe
JOBS=""
[ -n "${MC_JOBS:-}" ] && JOBS="--jobs $MC_JOBS"
CAMPAIGNS="none rotor lag gyro delay"
for g in "$@"; do
  grep -q '^\[law\.' "$g" || { echo "fault_mc.sh: $g has no [law.NAME] section" >&2; exit 2; }
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM

# One gains set: label, then the file whose [law.*] sections to append ("" = none).
run_set() {
  label=$1 gains=$2
  args=""
  for c in $CAMPAIGNS; do
    base="conf/sitl/mc_fault_$c.ini"
    [ "$c" = none ] && base=conf/sitl/mc_paper.ini
    scen=$base
    if [ -n "$gains" ]; then
      scen="$TMP/${label}_$c.ini"
      { cat "$base"; echo; sed -n '/^\[law\./,$p' "$gains"; } > "$scen"
    fi
    mkdir -p "$OUT/$label/$c"
    echo "fault_mc.sh: $label, $(basename "$base" .ini), $RUNS runs per law, seed $SEED"
    # shellcheck disable=SC2086
    "$MC" --scenario "$scen" --runs "$RUNS" --seed "$SEED" $JOBS ${FAULT_MC_SETS:-} \
          --out "$OUT/$label/$c/runs.csv" --report "$OUT/$label/$c"
    args="$args $c=$OUT/$label/$c/runs.csv"
  done
  title="Monte Carlo fault campaigns, $label ($RUNS runs per law, seed $SEED${FAULT_MC_SETS:+, $FAULT_MC_SETS}):"
  # shellcheck disable=SC2086
  "$PYTHON" tools/fault_mc_table.py --title "$title" --out "$OUT/$label/table.md" --compact "$OUT/$label/compact.md" \
    $args
}

run_set paper ""
for g in "$@"; do
  run_set "$(basename "$g" .ini)" "$g"
done
echo "fault_mc.sh: tables in $OUT/*/table.md"
