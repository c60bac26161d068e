#!/usr/bin/env bash
# Tune the run-time gains of smc_dob, ismc, indi_simple and indi (full INDI) in NPS, the same
# optimizer and budget for each (make nps-tune; tools/ppz/nps_tune.py,
# docs/PAPARAZZI.md section 12.1), into conf/nps_tuned.json.
#
#   scripts/nps_tune.sh [OUT_DIR]      (default out/nps_tune)
#
# TUNE_CONTROLLERS ("smc_dob ismc indi_simple indi"), TUNE_BUDGET (36 candidates after
# the start point), TUNE_POPSIZE (6), TUNE_SEED (1001: training draws, never
# the campaign's SEED), TUNE_RUNS (8 draws per candidate), JOBS (flights at
# once, default the number of cores). Builds what is missing first (as
# scripts/nps_campaign.sh).
set -euo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps_tune}
PYTHON=${PYTHON:-/usr/bin/python3}
TUNE_CONTROLLERS=${TUNE_CONTROLLERS:-smc_dob ismc indi_simple indi}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
CONTROLLERS="$TUNE_CONTROLLERS" NPS_CAMPAIGN_FLY=0 "$SRC/scripts/nps_campaign.sh" "$OUT/builds"
. "$SRC/scripts/ppz_env.sh"
for c in $TUNE_CONTROLLERS; do
  "$PYTHON" "$SRC/tools/ppz/nps_tune.py" "$c" "$OUT/$c" --budget "${TUNE_BUDGET:-36}" \
    --popsize "${TUNE_POPSIZE:-6}" --train-seed "${TUNE_SEED:-1001}" --train-runs "${TUNE_RUNS:-8}" \
    --jobs "${JOBS:-$(nproc)}"
done
