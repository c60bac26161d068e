#!/bin/sh
# The committed campaign tables are what the campaigns give (issue 18), at
# the committed size (200 runs per law). Too long for every `make test`
# (CTest label "campaign", run by .ci/run; docs/ROBUSTNESS.md 2 gives the
# times):
#   fault_mc  scripts/fault_mc.sh BUILD WORK 200 (the paper's gains and
#             conf/sitl/mc_tuned.ini's, 5 campaigns each): every
#             docs/robustness/fault_mc/<label>/{table,compact}.md byte for byte;
#   tuning    TUNING_REFS=0 scripts/tuning_report.sh BUILD WORK 200 (the best
#             law chosen on the training draws): the headings, table rows and
#             verdict lines of docs/tuning/tables_tuned.md (not its wall
#             times, nor its header, written for the four-process run of
#             docs/TUNING.md 6).
# usage: test_campaign_tables.sh fault_mc|tuning BUILD WORK   (both absolute)
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WHAT=$1
BUILD=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
export PYTHON="${PYTHON:-/usr/bin/python3}"
fail=0
case $WHAT in
  fault_mc)
    if ! "$SRC/scripts/fault_mc.sh" "$BUILD" "$WORK" 200 >"$WORK/run.log" 2>&1; then
      echo "FAIL: scripts/fault_mc.sh $BUILD $WORK 200 failed:"; tail -20 "$WORK/run.log"; exit 1
    fi
    for d in "$SRC"/docs/robustness/fault_mc/*/; do
      label=$(basename "$d")
      for f in table.md compact.md; do
        if cmp -s "$d/$f" "$WORK/$label/$f"; then
          echo "ok: fault_mc/$label/$f"
        else
          echo "FAIL: docs/robustness/fault_mc/$label/$f differs from what scripts/fault_mc.sh writes:"
          diff "$d/$f" "$WORK/$label/$f" | head -20 || true
          fail=1
        fi
      done
    done ;;
  tuning)
    if ! TUNING_REFS=0 "$SRC/scripts/tuning_report.sh" "$BUILD" "$WORK" 200 >"$WORK/run.log" 2>&1; then
      echo "FAIL: scripts/tuning_report.sh $BUILD $WORK 200 failed:"; tail -20 "$WORK/run.log"; exit 1
    fi
    rows() { grep -E '^(## |\| |- )' "$1"; }
    rows "$SRC/docs/tuning/tables_tuned.md" >"$WORK/committed.txt"
    rows "$WORK/tuned/tables.md" >"$WORK/made.txt"
    if cmp -s "$WORK/committed.txt" "$WORK/made.txt"; then
      echo "ok: tables_tuned.md, $(wc -l <"$WORK/made.txt") lines"
    else
      echo "FAIL: docs/tuning/tables_tuned.md differs from what scripts/tuning_report.sh writes:"
      diff "$WORK/committed.txt" "$WORK/made.txt" | head -20 || true
      fail=1
    fi ;;
  *)
    echo "usage: test_campaign_tables.sh fault_mc|tuning BUILD WORK" >&2; exit 2 ;;
esac
exit $fail
