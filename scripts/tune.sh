#!/usr/bin/env bash
# Tune every controller with the same procedure and budget (docs/TUNING.md
# section 3): tools/smc_tune.py per law (CMA-ES in log space, IPOP
# restarts, feasibility first) on the training and stress draws of SCENARIO
# at several aero scales and on each fault campaign, from the design rule's
# gains (budget cut until feasible). Only feasible gains are merged.
#
# usage: scripts/tune.sh [BUILD [OUT [EVALS]]]
#   BUILD  CMake build directory holding sw/sitl/smc_mc (default build)
#   OUT    output directory (default out/tune): OUT/LAW.ini, OUT/LAW.json, OUT/LAW.state.json,
#          OUT/sections.ini, OUT/mc_tuned.ini and OUT/tuned.ini (committed as conf/sitl/mc_tuned.ini, tuned.ini)
#   EVALS  smc_mc evaluations per law (default 100, the same for every law)
# Environment: TUNE_LAWS (default: every law), TUNE_SCENARIO (default conf/sitl/mc_paper.ini),
#   TUNE_FAULTS (fault campaign files, default conf/sitl/mc_fault_*.ini), TUNE_SETS (extra --set
#   assignments, space-separated), TUNE_ARGS (extra tools/smc_tune.py options), TUNE_RESUME=1
#   (continue each law's OUT/LAW.state.json), TUNE_PARALLEL=N (N searches at once, logs in
#   OUT/LAW.log; with MC_JOBS=1 each, N = cores), TUNE_MERGE_ONLY=1 (no search: merge the feasible
#   OUT/LAW.ini of earlier searches, scripts/tune_slurm.sh), PYTHON (default python3), MC_JOBS (default: all cores).
# Exit 1 when some law ended infeasible (its gains are left out), 2 on bad input, 3 when smc_mc could
# not run (rerun with TUNE_RESUME=1).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out/tune}
EVALS=${3:-100}
PY=${PYTHON:-python3}
LAWS=${TUNE_LAWS:-"ismc intsmc smc_dob ntsmc_dob svntsmc_dob pid indi smc ntsmc svntsmc svntsmc_fa"}
SCEN=${TUNE_SCENARIO:-conf/sitl/mc_paper.ini}
MC="$BUILD/sw/sitl/smc_mc"
export SMC_SITL="${SMC_SITL:-$BUILD/sw/sitl/smc_sitl}" # the tools read the simulator's facts from its --describe
if [ ! -x "$MC" ]; then
  echo "tune.sh: $MC not found: build first (make)" >&2
  exit 2
fi
FAULTS=${TUNE_FAULTS-$(ls conf/sitl/mc_fault_*.ini 2>/dev/null || true)}
ARGS=""
[ -n "${MC_JOBS:-}" ] && ARGS="--jobs $MC_JOBS"
for s in ${TUNE_SETS:-}; do ARGS="$ARGS --set $s"; done
for f in $FAULTS; do ARGS="$ARGS --fault-campaign $f"; done
ARGS="$ARGS ${TUNE_ARGS:-}"
mkdir -p "$OUT"
: > "$OUT/sections.ini"
BAD=""
T0=$(date +%s)
# One law: its search (or, TUNE_MERGE_ONLY=1, the record of an earlier one); exit code in OUT/LAW.rc.
tune_law() {
  law=$1
  rc=0
  RES=""
  [ "${TUNE_RESUME:-0}" = 1 ] && [ -f "$OUT/$law.state.json" ] && RES="--resume"
  t=$(date +%s)
  if [ "${TUNE_MERGE_ONLY:-0}" = 1 ]; then
    # the record of that search: feasible and finished, or left out
    "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if r["status"] == "done" and r["best"]["feasible"] else 1)' \
          "$OUT/$law.json" 2>/dev/null && [ -f "$OUT/$law.ini" ] || rc=1
  else
    # shellcheck disable=SC2086
    "$PY" tools/smc_tune.py --smc-mc "$MC" --scenario "$SCEN" --law "$law" --evals "$EVALS" $ARGS $RES \
          --out "$OUT/$law.ini" || rc=$?
  fi
  echo "$rc" > "$OUT/$law.rc"
  echo "tune.sh: $law: exit $rc, $(($(date +%s) - t)) s" >&2
}
PAR=${TUNE_PARALLEL:-1}
case $PAR in ''|*[!0-9]*|0) echo "tune.sh: TUNE_PARALLEL=$PAR: expected a positive integer" >&2; exit 2 ;; esac
if [ "$PAR" -eq 1 ]; then
  for law in $LAWS; do tune_law "$law"; done
else
  # PAR searches at a time, each law's progress in OUT/LAW.log
  running=0
  for law in $LAWS; do
    tune_law "$law" > "$OUT/$law.log" 2>&1 &
    running=$((running + 1))
    if [ "$running" -ge "$PAR" ]; then wait -n; running=$((running - 1)); fi
  done
  wait
fi
for law in $LAWS; do
  rc=$(cat "$OUT/$law.rc" 2>/dev/null || echo 3)
  case $rc in
    0) cat "$OUT/$law.ini" >> "$OUT/sections.ini"; echo >> "$OUT/sections.ini" ;;
    1) echo "tune.sh: $law: no feasible gains within $EVALS evaluations: left out of $OUT/sections.ini" >&2
       BAD="$BAD $law" ;;
    *) echo "tune.sh: $law: exit $rc (bad input or smc_mc failed; TUNE_RESUME=1 continues)" >&2; exit "$rc" ;;
  esac
done
echo "tune.sh: $(($(date +%s) - T0)) s for: $LAWS" >&2
# The tuned campaign: the scenario's keys, every law in mc.laws (its default)
# and the feasible law sections (conf/sitl/mc_tuned.ini is this file, committed).
{
  echo "# Tuned campaign (docs/TUNING.md): $SCEN (its keys below, its leading"
  echo "# comment dropped) with each law's tuned gains in its [law.NAME] section"
  echo "# (scripts/tune.sh, $EVALS evaluations per law; only feasible gains are merged)."
  [ -n "$BAD" ] && echo "# Without a section (no feasible gains found, their defaults fly):$BAD"
  echo "#   build/sw/sitl/smc_mc --scenario conf/sitl/mc_tuned.ini --runs 200 --seed 1 --out runs.csv"
  echo "# Held-out tables at five aero scales and the fault campaigns: scripts/tuning_report.sh."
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
if [ -n "$BAD" ]; then
  echo "tune.sh: infeasible (left out):$BAD" >&2
  exit 1
fi
