#!/usr/bin/env bash
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# scripts/tune.sh on a Slurm cluster (docs/TUNING.md section 6): a job array
# with one task per controller (tools/smc_tune.py, the same budget and
# options for each, its own resumable state OUT/LAW.state.json, so a
# preempted and requeued task continues where it stopped), and a job that
# runs after all of them (--dependency=afterany: an infeasible law exits 1
# and is left out, not a reason to lose the others) and merges the feasible
# sections into OUT/sections.ini, OUT/mc_tuned.ini and OUT/tuned.ini exactly
# as scripts/tune.sh does (TUNE_MERGE_ONLY=1).
#
# usage: scripts/tune_slurm.sh [-b BUILD] [-o OUT] [-e EVALS] [-c CPUS] [-p PARTITION] [-t TIME] [-W]
#                              [-- LAW...]
#   -b BUILD  build directory holding sw/sitl/smc_mc (default build), on a shared file system
#   -o OUT    output directory (default out/tune), shared; job scripts and logs in OUT/slurm
#   -e EVALS  evaluations per law (default 100)
#   -c CPUS   CPUs per law (smc_mc --jobs; default 2)
#   -p, -t    sbatch --partition / --time
#   -W        wait for the merge job (sbatch --wait) and return its status
#   LAW...    default: scripts/tune.sh's list (TUNE_LAWS)
# The environment (TUNE_SCENARIO, TUNE_FAULTS, TUNE_SETS, TUNE_ARGS, PYTHON) is
# passed to the jobs (sbatch exports it). Prints the two job ids.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/slurm_lib.sh
BUILD=build OUT=out/tune EVALS=100 CPUS=2 PART="" TIME="" WAIT=0
while getopts "b:o:e:c:p:t:W" opt; do
  case $opt in
    b) BUILD=$OPTARG ;;
    o) OUT=$OPTARG ;;
    e) EVALS=$OPTARG ;;
    c) CPUS=$OPTARG ;;
    p) PART=$OPTARG ;;
    t) TIME=$OPTARG ;;
    W) WAIT=1 ;;
    *) sed -n '14,26p' "$0" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ "${1:-}" = "--" ] && shift
LAWS=("$@")
[ ${#LAWS[@]} -gt 0 ] || read -r -a LAWS <<< "${TUNE_LAWS:-ismc intsmc smc_dob ntsmc_dob svntsmc_dob pid indi smc ntsmc svntsmc svntsmc_fa}"
slurm_posint tune_slurm -e "$EVALS"
slurm_posint tune_slurm -c "$CPUS"
slurm_need_sbatch tune_slurm
[ -x "$BUILD/sw/sitl/smc_mc" ] || { echo "tune_slurm: $BUILD/sw/sitl/smc_mc not found: build first (make)" >&2; exit 2; }
BUILD=$(cd "$BUILD" && pwd)
mkdir -p "$OUT/slurm"
OUT=$(cd "$OUT" && pwd)
W=$OUT/slurm
q() { printf ' %q' "$@"; }
# One task per law: scripts/tune.sh for that law alone, resuming its state.
{
  echo '#!/usr/bin/env bash'
  echo 'set -eu'
  echo "cd $(printf %q "$PWD")"
  echo "LAWS=($(q "${LAWS[@]}"))"
  echo 'LAW=${LAWS[$SLURM_ARRAY_TASK_ID]}'
  echo "export MC_JOBS=$CPUS TUNE_RESUME=1 TUNE_LAWS=\$LAW"
  # its own sections file: the merge job below collects the feasible ones
  echo "exec scripts/tune.sh $(printf %q "$BUILD") $(printf %q "$OUT")/law_\$LAW $EVALS"
} > "$W/law.sh"
{
  echo '#!/usr/bin/env bash'
  echo 'set -eu'
  echo "cd $(printf %q "$PWD")"
  echo "for l in$(q "${LAWS[@]}"); do"
  echo "  for f in ini json state.json; do [ -f $(printf %q "$OUT")/law_\$l/\$l.\$f ] && cp $(printf %q "$OUT")/law_\$l/\$l.\$f $(printf %q "$OUT")/; done"
  echo "done"
  echo "TUNE_MERGE_ONLY=1 TUNE_LAWS=$(printf %q "${LAWS[*]}") exec scripts/tune.sh $(printf %q "$BUILD") $(printf %q "$OUT") $EVALS"
} > "$W/merge.sh"
chmod +x "$W/law.sh" "$W/merge.sh"
slurm_sbatch_base "$PART" "$TIME"
array=$("${SB[@]}" --job-name smc_tune --array "0-$((${#LAWS[@]} - 1))" --cpus-per-task "$CPUS" --requeue \
        --output "$W/law_%a.log" "$W/law.sh")
array=${array%%;*}
echo "tune_slurm: laws: job $array (array 0-$((${#LAWS[@]} - 1)): ${LAWS[*]}; $CPUS CPUs each)"
MERGE=("${SB[@]}" --job-name smc_tune_merge --dependency "afterany:$array" --cpus-per-task 1
       --output "$W/merge.log")
[ "$WAIT" -eq 1 ] && MERGE+=(--wait)
merge=$("${MERGE[@]}" "$W/merge.sh") || {
  echo "tune_slurm: merge job exit non-zero: a law ended infeasible (left out) or a job failed (see $W/*.log)" >&2
  exit 1
}
merge=${merge%%;*}
echo "tune_slurm: merge: job $merge (after every law) -> $OUT/sections.ini, mc_tuned.ini, tuned.ini"
