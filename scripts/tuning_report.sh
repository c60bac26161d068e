#!/bin/sh
# The held-out tables of docs/TUNING.md section 5: every law of
# conf/sitl/mc_tuned.ini (tuned gains) at aero scales 0.02, 0.1, 0.2, 0.5
# and 1.0 and on each fault campaign (conf/sitl/mc_fault_*.ini with the tuned
# law sections), on the draws of seed 1 (the tuner trains on seeds 1001 and
# 2002), the best sliding-mode-family law chosen on the training draws and
# compared with INDI, PID and INDI flown with that law's equivalent linear
# gains by paired bootstrap intervals; then, for reference, the paper's gains
# (conf/sitl/mc_paper.ini) and tools/smc_design.py's gains alone.
#
# usage: scripts/tuning_report.sh [BUILD [OUT [RUNS]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/tuning): OUT/{tuned,paper,design}/COND/runs.csv, OUT/*/tables.md
#   RUNS   draws per law and condition (default 200)
# Environment: PYTHON (default python3), MC_SEED (default 1), MC_JOBS (default: all cores),
# TUNING_SCALES (default 0.02,0.1,0.2,0.5,1), TUNING_FAULTS (default conf/sitl/mc_fault_*.ini),
# TUNING_SCENARIO (default conf/sitl/mc_tuned.ini), TUNING_REFS=0 (skip the paper and design tables),
# TUNING_EQUIV (a [law.indi] INI of the best law's equivalent gains; default auto: tools/equivalent_gains.py
# of the best law chosen on the training draws).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
export SMC_SITL="${SMC_SITL:-$BUILD/sw/sitl/smc_sitl}" # the tools read the simulator's facts from its --describe
OUT=${2:-out/tuning}
RUNS=${3:-200}
PY=${PYTHON:-python3}
SEED=${MC_SEED:-1}
SCALES=${TUNING_SCALES:-0.02,0.1,0.2,0.5,1}
SCEN=${TUNING_SCENARIO:-conf/sitl/mc_tuned.ini}
FAULTS=${TUNING_FAULTS-$(ls conf/sitl/mc_fault_*.ini 2>/dev/null || true)}
JOBS=""
[ -n "${MC_JOBS:-}" ] && JOBS="--jobs $MC_JOBS"
FARGS=""
for f in $FAULTS; do FARGS="$FARGS --fault-campaign $f"; done
mkdir -p "$OUT"
EQ="--equivalent-ini ${TUNING_EQUIV:-auto}"
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario "$SCEN" \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" $FARGS $EQ --label "tuned gains" $JOBS --out "$OUT/tuned"
[ "${TUNING_REFS:-1}" = 0 ] && { echo "tuning_report.sh: tables in $OUT/tuned/tables.md"; exit 0; }
# The paper's gains (and the observer laws' defaults) on the same draws.
PAPER=conf/sitl/mc_paper.ini
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario "$PAPER" --no-paired \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" --label "paper's gains, observer defaults" $JOBS \
      --out "$OUT/paper"
# The design rule's gains alone (tools/smc_design.py, no search), same draws.
mkdir -p "$OUT/design"
DESIGN="$OUT/design/mc_design.ini"
{ cat "$PAPER"; echo; "$PY" tools/smc_design.py --scenario conf/sitl/mc_paper.ini --format ini; } > "$DESIGN"
# shellcheck disable=SC2086
"$PY" tools/tuning_report.py --smc-mc "$BUILD/sw/sitl/smc_mc" --scenario "$DESIGN" --no-paired \
      --runs "$RUNS" --seed "$SEED" --scales "$SCALES" --label "design rule's gains" $JOBS \
      --out "$OUT/design"
echo "tuning_report.sh: tables in $OUT/{tuned,paper,design}/tables.md"
