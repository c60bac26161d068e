#!/bin/sh
# Every campaign figure of the docs, regenerated in one command (issue 18):
# after a change of the simulator or of a law, this rewrites the committed
# summaries and tables and then the docs' generated blocks from them.
#
#   1. scripts/mc.sh BUILD docs/robustness 200: docs/robustness/*/summary.md
#      (CTest robustness_summaries);
#   1b. scripts/fault_table.sh BUILD tanh|sign: docs/robustness/fault_table/
#      {tanh,sign}.md, the single fault runs (CTest robustness_fault_table);
#   2. scripts/fault_mc.sh BUILD OUT/fault_mc 200: docs/robustness/fault_mc/
#      {paper,mc_tuned}/{table,compact}.md (CTest campaign_fault_mc_tables);
#   3. scripts/tuning_report.sh BUILD OUT/tuning 200: docs/tuning/tables_
#      {tuned,paper,design}.md (CTest campaign_tuning_tables, the tuned one);
#   4. tools/docs_tables.py: the blocks of README.md, docs/ROBUSTNESS.md and
#      docs/TUNING.md made from them (CTest docs_tables).
#
# usage: scripts/docs_figures.sh [BUILD [OUT]]   (defaults: build out)
# Environment: DOCS_FIGURES (the parts to run, default "mc fault_table fault_mc tuning";
# the docs' blocks are rewritten whatever is chosen), PYTHON (default
# /usr/bin/python3), MC_JOBS (default: all cores). Times on the 2-core
# machine: docs/ROBUSTNESS.md section 2, "Regenerating the figures".
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-out}
PARTS=${DOCS_FIGURES:-mc fault_table fault_mc tuning}
PYTHON=${PYTHON:-/usr/bin/python3}
export PYTHON
mkdir -p "$OUT"
if [ ! -x "$BUILD/sw/sitl/smc_mc" ] || [ ! -x "$BUILD/sw/sitl/smc_sitl" ]; then
  echo "docs_figures.sh: $BUILD/sw/sitl/smc_mc or smc_sitl not found: build first (make build)" >&2
  exit 2
fi
for part in $PARTS; do
  case $part in
    mc)
      echo "docs_figures.sh: the Monte Carlo summaries (scripts/mc.sh)"
      scripts/mc.sh "$BUILD" docs/robustness 200 ;;
    fault_table)
      echo "docs_figures.sh: the single-run fault tables (scripts/fault_table.sh)"
      mkdir -p docs/robustness/fault_table
      for sw in tanh sign; do
        scripts/fault_table.sh "$BUILD" "$sw" >"$OUT/fault_table_$sw.md"
        mv "$OUT/fault_table_$sw.md" "docs/robustness/fault_table/$sw.md"
      done ;;
    fault_mc)
      echo "docs_figures.sh: the Monte Carlo fault tables (scripts/fault_mc.sh)"
      scripts/fault_mc.sh "$BUILD" "$OUT/fault_mc" 200
      for label in paper mc_tuned; do
        mkdir -p "docs/robustness/fault_mc/$label"
        cp "$OUT/fault_mc/$label/table.md" "$OUT/fault_mc/$label/compact.md" "docs/robustness/fault_mc/$label/"
      done ;;
    tuning)
      echo "docs_figures.sh: the held-out tuning tables (scripts/tuning_report.sh)"
      SMC_SITL="$BUILD/sw/sitl/smc_sitl" PYTHON="$PYTHON" scripts/tuning_report.sh "$BUILD" "$OUT/tuning" 200
      for set in tuned paper design; do
        cp "$OUT/tuning/$set/tables.md" "docs/tuning/tables_$set.md"
      done ;;
    *)
      echo "docs_figures.sh: DOCS_FIGURES: '$part' is not one of mc, fault_table, fault_mc, tuning" >&2
      exit 2 ;;
  esac
done
"$PYTHON" tools/docs_tables.py
echo "docs_figures.sh: done; git diff docs/ README.md shows what moved"
