#!/bin/sh
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# scripts/mc_slurm.sh refuses a bad -n before it needs Slurm (docs/SCALING.md
# section 2): 0, a leading zero, more shards than --merge takes, a non-number.
# usage: test_slurm_args.sh SOURCE_DIR
set -u
SRC=$1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
T=$(mktemp -d /tmp/smc_slurm_args.XXXXXX)
trap 'rm -rf "$T"' EXIT
for n in 0 01 1001 99999 x -1 ""; do
  "$SRC/scripts/mc_slurm.sh" -n "$n" -- --scenario x.ini --runs 10 --out "$T/r.csv" >"$T/out" 2>"$T/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "-n '$n': exit $rc, want 2"
  grep -q "^mc_slurm: -n $n: " "$T/err" || { fail "-n '$n': message: $(cat "$T/err")"; }
done
# -n 1 passes the check and reaches sbatch (a stand-in here that records its call)
mkdir -p "$T/bin"
printf '#!/bin/sh\necho "$*" >> %s/sbatch.calls\nexit 1\n' "$T" >"$T/bin/sbatch"
chmod +x "$T/bin/sbatch"
PATH="$T/bin:$PATH" "$SRC/scripts/mc_slurm.sh" -n 1 -- --scenario x.ini --runs 10 --out "$T/r.csv" >"$T/out" 2>"$T/err"
grep -q -- "-n 1" "$T/err" && fail "-n 1 refused: $(cat "$T/err")"
grep -q -- "--array 1-1" "$T/sbatch.calls" || fail "-n 1: no one-shard array submitted: $(cat "$T/sbatch.calls" 2>/dev/null)"
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
