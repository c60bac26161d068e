#!/bin/sh
# The Monte Carlo robustness campaign of docs/ROBUSTNESS.md: both campaigns,
# every law, CSV + Markdown report + box plots per campaign.
#
# usage: scripts/mc.sh [BUILD [OUT [RUNS]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/mc); OUT/<campaign>/{runs.csv,report.md,summary.md,box_*.png}
#   RUNS   runs per law (default 200; the committed summaries use 200)
# Environment: PYTHON (a python3 with matplotlib; default /usr/bin/python3),
# MC_SEED (default 1), MC_JOBS (default: all cores).
# docs/robustness/*/summary.md (committed; CTest robustness_summaries compares) is
# regenerated with: scripts/mc.sh build docs/robustness (the rest there is not committed)
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/mc}
RUNS=${3:-200}
SEED=${MC_SEED:-1}
MC="$BUILD/sw/sitl/smc_mc"
if [ ! -x "$MC" ]; then
  echo "mc.sh: $MC not found: build first (cmake -S . -B $BUILD && cmake --build $BUILD)" >&2
  exit 2
fi
if [ -z "${PYTHON:-}" ]; then
  PYTHON=/usr/bin/python3
fi
export PYTHON
JOBS=""
[ -n "${MC_JOBS:-}" ] && JOBS="--jobs $MC_JOBS"

for campaign in mc_paper mc_wind; do
  mkdir -p "$OUT/$campaign"
  echo "mc.sh: $campaign, $RUNS runs per law, seed $SEED"
  # shellcheck disable=SC2086
  "$MC" --scenario "conf/sitl/$campaign.ini" --runs "$RUNS" --seed "$SEED" $JOBS \
        --out "$OUT/$campaign/runs.csv" --report "$OUT/$campaign"
done
# Sensitivity of the paper campaign (docs/ROBUSTNESS.md "Why the SMC laws
# diverge"): CoM offset known exactly; the paper's switching gain x5; no
# plant spread at all (wind turbulence and noise only). Half the runs.
HALF=$(( (RUNS + 1) / 2 ))
run_sens() {
  name=$1; shift
  mkdir -p "$OUT/$name"
  echo "mc.sh: $name ($*), $HALF runs per law"
  # shellcheck disable=SC2086
  "$MC" --scenario conf/sitl/mc_paper.ini "$@" --runs "$HALF" --seed "$SEED" $JOBS \
        --out "$OUT/$name/runs.csv" --report "$OUT/$name"
}
run_sens sens_c_known --set mc.c_spread=0
run_sens sens_mu30 --set ctrl.mu=30
run_sens sens_nominal --set mc.J_spread=0 --set mc.c_spread=0 --set mc.kT_spread=0 \
         --set mc.kM_spread=0 --set mc.tau_spread=0
echo "mc.sh: reports in $OUT/*/report.md"
