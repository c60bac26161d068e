#!/usr/bin/env bash
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# A Monte Carlo campaign on a Slurm cluster (docs/SCALING.md): a job array
# of N shards (smc_mc --shard K/N, each on C cores, each --resume-able if
# preempted and requeued) and a job that depends on all of them
# (--dependency=afterok) and merges the parts (smc_mc --merge, the same bytes
# as one process would write) and, with -r, writes the report.
#
# usage: scripts/mc_slurm.sh [-b BUILD] [-n SHARDS] [-c CPUS] [-w WORKDIR] [-p PARTITION]
#                            [-t TIME] [-r REPORT_DIR] [-W] -- SMC_MC_ARGS... --out RUNS.csv
#   SMC_MC_ARGS  the campaign as for smc_mc: --scenario FILE --runs N [--seed S] [--set ...]
#                and --out RUNS.csv (the merged file); no --jobs, --shard, --report
#   -b BUILD     build directory holding sw/sitl/smc_mc (default build); it must be
#                visible at the same path on the compute nodes (shared file system)
#   -n SHARDS    array size (default 4); -c CPUS per shard (default 2)
#   -w WORKDIR   where the parts, job scripts and logs go (default RUNS.csv.d)
#   -p, -t       sbatch --partition / --time (default: the cluster's)
#   -r DIR       report directory, written by the merge job
#   -W           wait until the merge job has finished (sbatch --wait) and
#                return its status
# Prints the two job ids. Without a scheduler, GNU parallel runs the same
# shards over ssh (docs/SCALING.md).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/slurm_lib.sh
BUILD=build SHARDS=4 CPUS=2 WORK="" PART="" TIME="" REPORT="" WAIT=0
while getopts "b:n:c:w:p:t:r:W" opt; do
  case $opt in
    b) BUILD=$OPTARG ;;
    n) SHARDS=$OPTARG ;;
    c) CPUS=$OPTARG ;;
    w) WORK=$OPTARG ;;
    p) PART=$OPTARG ;;
    t) TIME=$OPTARG ;;
    r) REPORT=$OPTARG ;;
    W) WAIT=1 ;;
    *) sed -n '9,26p' "$0" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
ARGS=() OUT=""
while [ $# -gt 0 ]; do
  case $1 in
    --out) OUT=${2:-}; shift 2 ;;
    --jobs|--shard|--report|--resume|--merge)
      echo "mc_slurm: $1 is set by this script (see -c, -n, -r)" >&2; exit 2 ;;
    *) ARGS+=("$1"); shift ;;
  esac
done
[ -n "$OUT" ] || { echo "mc_slurm: --out RUNS.csv is required" >&2; exit 2; }
case $SHARDS in ''|*[!0-9]*|0|0*) echo "mc_slurm: -n $SHARDS: expected a positive integer without leading zeros" >&2; exit 2 ;; esac
[ "${#SHARDS}" -le 4 ] && [ "$SHARDS" -le 1000 ] || { echo "mc_slurm: -n $SHARDS: at most 1000 shards (smc_mc --merge takes up to 1000 parts)" >&2; exit 2; }
slurm_posint mc_slurm -c "$CPUS"
slurm_need_sbatch mc_slurm
MC=$(cd "$BUILD/sw/sitl" 2>/dev/null && pwd)/smc_mc
[ -x "$MC" ] || { echo "mc_slurm: $BUILD/sw/sitl/smc_mc not found: build first (make)" >&2; exit 2; }
WORK=${WORK:-$OUT.d}
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
OUT_ABS=$(cd "$(dirname "$OUT")" && pwd)/$(basename "$OUT")

# The shard and merge job scripts, every argument quoted as given.
q() { printf ' %q' "$@"; }
{
  echo '#!/usr/bin/env bash'
  echo 'set -eu'
  echo "cd $(printf %q "$PWD")"
  echo "K=\$SLURM_ARRAY_TASK_ID"
  echo "exec$(q "$MC" "${ARGS[@]}") --shard \"\$K/$SHARDS\" --jobs $CPUS --resume --out $(printf %q "$WORK")/part_\$K.csv"
} > "$WORK/shard.sh"
PARTS=()
for k in $(seq 1 "$SHARDS"); do PARTS+=("$WORK/part_$k.csv"); done
{
  echo '#!/usr/bin/env bash'
  echo 'set -eu'
  echo "cd $(printf %q "$PWD")"
  if [ -n "$REPORT" ]; then
    echo "exec$(q "$MC" --merge --out "$OUT_ABS" --report "$REPORT" "${PARTS[@]}")"
  else
    echo "exec$(q "$MC" --merge --out "$OUT_ABS" "${PARTS[@]}")"
  fi
} > "$WORK/merge.sh"
chmod +x "$WORK/shard.sh" "$WORK/merge.sh"

slurm_sbatch_base "$PART" "$TIME"
array=$("${SB[@]}" --job-name smc_mc --array "1-$SHARDS" --cpus-per-task "$CPUS" --requeue \
        --output "$WORK/shard_%a.log" "$WORK/shard.sh")
array=${array%%;*}
echo "mc_slurm: shards: job $array (array 1-$SHARDS, $CPUS CPUs each), parts in $WORK"
MERGE=("${SB[@]}" --job-name smc_mc_merge --dependency "afterok:$array" --kill-on-invalid-dep=yes
       --cpus-per-task 1 --output "$WORK/merge.log")
[ "$WAIT" -eq 1 ] && MERGE+=(--wait)
merge=$("${MERGE[@]}" "$WORK/merge.sh") || { echo "mc_slurm: merge job failed (see $WORK/*.log)" >&2; exit 1; }
merge=${merge%%;*}
echo "mc_slurm: merge: job $merge (after every shard succeeded) -> $OUT_ABS"
