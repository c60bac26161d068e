#!/bin/sh
# The committed Monte Carlo summaries are what the campaigns give (issue 18):
# run scripts/mc.sh (every campaign of docs/robustness/, 200 runs per law)
# into WORK and require each docs/robustness/<campaign>/summary.md byte for
# byte, which includes the SHA-256 of the campaign's runs.csv.
# usage: test_summaries.sh BUILD WORK   (both absolute; BUILD holds sw/sitl/smc_mc)
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
if ! PYTHON="${PYTHON:-/usr/bin/python3}" "$SRC/scripts/mc.sh" "$BUILD" "$WORK" >"$WORK/mc.log" 2>&1; then
  echo "FAIL: scripts/mc.sh $BUILD $WORK failed:"
  tail -20 "$WORK/mc.log"
  exit 1
fi
fail=0
made=$(ls "$WORK"/*/summary.md | wc -l)
committed=$(ls "$SRC"/docs/robustness/*/summary.md | wc -l)
if [ "$made" -ne "$committed" ]; then
  echo "FAIL: scripts/mc.sh wrote $made summaries, docs/robustness/ has $committed"
  fail=1
fi
for d in "$SRC"/docs/robustness/*/summary.md; do
  c=$(basename "$(dirname "$d")")
  if cmp -s "$d" "$WORK/$c/summary.md"; then
    echo "ok: $c"
  else
    echo "FAIL: docs/robustness/$c/summary.md differs from what scripts/mc.sh writes ($WORK/$c/summary.md):"
    diff "$d" "$WORK/$c/summary.md" | head -20 || true
    fail=1
  fi
done
exit $fail
