#!/bin/sh
# The committed single-run fault tables (docs/robustness/fault_table/{tanh,sign}.md,
# quoted by docs/ROBUSTNESS.md 3 as generated blocks) are what
# scripts/fault_table.sh writes, byte for byte (issue 18): 2 x 99 runs of
# smc_sitl, about 20 CPU s.
# usage: test_fault_table.sh BUILD WORK   (both absolute)
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
fail=0
for sw in tanh sign; do
  if ! "$SRC/scripts/fault_table.sh" "$BUILD" "$sw" >"$WORK/$sw.md" 2>"$WORK/$sw.err"; then
    echo "FAIL: scripts/fault_table.sh $BUILD $sw failed:"; cat "$WORK/$sw.err"; exit 1
  fi
  if cmp -s "$SRC/docs/robustness/fault_table/$sw.md" "$WORK/$sw.md"; then
    echo "ok: fault_table/$sw.md"
  else
    echo "FAIL: docs/robustness/fault_table/$sw.md differs from what scripts/fault_table.sh $sw writes:"
    diff "$SRC/docs/robustness/fault_table/$sw.md" "$WORK/$sw.md" | head -20 || true
    fail=1
  fi
done
exit $fail
