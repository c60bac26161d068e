#!/bin/sh
# The held-out tables of docs/TUNING.md section 5: every law of
# conf/sitl/mc_tuned.ini (tuned gains), of conf/sitl/mc_paper.ini (the
# paper's gains, for reference) and with tools/smc_design.py's gains (the
# rule alone) at aero scales 0.02, 0.1, 0.2, 0.5 and 1.0,
# on the draws of seed 1 (the tuner trains on seeds 1001 and 2002).
#
# usage: scripts/tuning_report.sh [BUILD [OUT [RUNS]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/tuning): OUT/{tuned,paper,design}/scale_S/runs.csv, OUT/*/tables.md
#   RUNS   draws per law and scale (default 200)
# Environment: PYTHON (default python3), MC_SEED (default 1), MC_JOBS (default: all cores),
# TUNING_SCALES (default 0.02,0.1,0.2,0.5,1).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/tuning}
RUNS=${3:-200}
PY=${PYTHON:-python3}
SEED=${MC_SEED:-1}
SCALES=${TUNING_SCALES:-0.02,0.1,0.2,0.5,1}
JOBS=""
[ -n "${MC_JOBS:-}" ] && JOBS="--jobs $MC_JOBS"
mkdir -p "$OUT/tuned" "$OUT/paper"
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario conf/sitl/mc_tuned.ini \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" --label "tuned gains" $JOBS --out "$OUT/tuned"
# The paper's gains (and the observer laws' defaults) on the same draws.
PAPER=conf/sitl/mc_paper.ini
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario "$PAPER" \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" --label "paper's gains, observer defaults" $JOBS \
      --out "$OUT/paper"
# The design rule's gains alone (tools/smc_design.py, no search), same draws.
mkdir -p "$OUT/design"
DESIGN="$OUT/design/mc_design.ini"
{ cat "$PAPER"; echo; "$PY" tools/smc_design.py --scenario conf/sitl/mc_paper.ini --format ini; } > "$DESIGN"
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario "$DESIGN" \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" --label "design rule's gains" $JOBS \
      --out "$OUT/design"
echo "tuning_report.sh: tables in $OUT/{tuned,paper,design}/tables.md"
