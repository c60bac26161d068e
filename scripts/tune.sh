#!/bin/sh
# Tune every law's gains with the same search and budget (docs/TUNING.md
# section 3): tools/smc_tune.py per law on the training + stress draws of
# SCENARIO, starting from tools/smc_design.py's rule, then held-out report.
#
# usage: scripts/tune.sh [BUILD [OUT [EVALS]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/tune): OUT/LAW.ini, OUT/LAW.json, OUT/sections.ini,
#          OUT/mc_tuned.ini and OUT/tuned.ini (committed as conf/sitl/mc_tuned.ini, tuned.ini)
#   EVALS  evaluations per law (default 120; the committed gains use 120)
# Environment: TUNE_LAWS (default: every law), TUNE_SCENARIO (default
# conf/sitl/mc_paper.ini), TUNE_SETS (extra --set assignments, space-separated),
# PYTHON (default python3), MC_JOBS (default: all cores).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/tune}
EVALS=${3:-120}
PY=${PYTHON:-python3}
LAWS=${TUNE_LAWS:-"smc ntsmc svntsmc svntsmc_fa smc_dob ntsmc_dob svntsmc_dob pid indi"}
SCEN=${TUNE_SCENARIO:-conf/sitl/mc_paper.ini}
MC="$BUILD/sw/sitl/smc_mc"
if [ ! -x "$MC" ]; then
  echo "tune.sh: $MC not found: build first (make)" >&2
  exit 2
fi
JOBS=""
[ -n "${MC_JOBS:-}" ] && JOBS="--jobs $MC_JOBS"
SETS=""
for s in ${TUNE_SETS:-}; do SETS="$SETS --set $s"; done
mkdir -p "$OUT"
: > "$OUT/sections.ini"
for law in $LAWS; do
  rc=0
  # shellcheck disable=SC2086
  "$PY" tools/smc_tune.py --smc-mc "$MC" --scenario "$SCEN" --law "$law" --evals "$EVALS" $JOBS $SETS \
        --out "$OUT/$law.ini" || rc=$?
  if [ "$rc" -eq 2 ]; then exit 2; fi
  [ "$rc" -eq 1 ] && echo "tune.sh: $law: no feasible gains found within $EVALS evaluations" >&2
  cat "$OUT/$law.ini" >> "$OUT/sections.ini"
  echo >> "$OUT/sections.ini"
done
# The tuned campaign: the scenario's keys, every tuned law in mc.laws, and
# the law sections (conf/sitl/mc_tuned.ini is this file, committed).
{
  echo "# Tuned campaign (docs/TUNING.md): $SCEN (its keys below, its leading"
  echo "# comment dropped) with every law in mc.laws and each law's tuned gains in"
  echo "# its [law.NAME] section (scripts/tune.sh, $EVALS evaluations per law):"
  echo "#   build/sw/sitl/smc_mc --scenario conf/sitl/mc_tuned.ini --runs 200 --seed 1 --out runs.csv"
  echo "# Held-out tables at five aero scales: scripts/tuning_report.sh."
  sed '1,/^\[/{/^#/d}' "$SCEN" | grep -v '^ *laws *='

  echo
  echo "# mc.laws is left at its default, every registered law (smc_mc), so that"
  echo "# smc_sitl, which has no mc.laws key, runs this file too."
  echo
  cat "$OUT/sections.ini"
} > "$OUT/mc_tuned.ini"
# The single-run file: the paper scenario with the same sections.
{
  echo "# The paper scenario (conf/sitl/paper.ini, its keys below) with every law's"
  echo "# tuned gains in its [law.NAME] section (docs/TUNING.md, scripts/tune.sh):"
  echo "#   build/sw/sitl/smc_sitl --scenario conf/sitl/tuned.ini --set run.law=smc_dob --out log.csv"
  sed '1,/^\[/{/^#/d}' conf/sitl/paper.ini
  echo
  cat "$OUT/sections.ini"
} > "$OUT/tuned.ini"
echo "tune.sh: tuned sections in $OUT/sections.ini, campaign $OUT/mc_tuned.ini, single runs $OUT/tuned.ini"
