#!/usr/bin/env bash
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# The NPS campaign (scripts/nps_campaign.sh) on a Slurm cluster: the builds
# here (one per controller, before anything is submitted), then a job array
# of SHARDS shards (shard K flies the runs r with r % SHARDS == K, CPUS
# flights at once, resumable: a requeued shard skips the flights it has
# recorded) and a report job that depends on all of them (afterok) and
# merges every shard's rows into OUT_DIR/summary.json.
#
# usage: scripts/nps_slurm.sh [-n SHARDS] [-c CPUS] [-p PARTITION] [-t TIME] [-W] OUT_DIR
#   RUNS, SEED, CONTROLLERS, NPS_TIME_FACTOR and PAPARAZZI_HOME from the
#   environment as for make nps-campaign; OUT_DIR and the Paparazzi build
#   must be on a file system the compute nodes share. -W waits for the
#   report job and returns its status.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/slurm_lib.sh
SHARDS=4 CPUS=2 PART="" TIME="" WAIT=0
while getopts "n:c:p:t:W" opt; do
  case $opt in
    n) SHARDS=$OPTARG ;;
    c) CPUS=$OPTARG ;;
    p) PART=$OPTARG ;;
    t) TIME=$OPTARG ;;
    W) WAIT=1 ;;
    *) sed -n '12,17p' "$0" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "nps_slurm: exactly one OUT_DIR expected" >&2; exit 2; }
slurm_posint nps_slurm -n "$SHARDS"
slurm_posint nps_slurm -c "$CPUS"
slurm_need_sbatch nps_slurm
mkdir -p "$1"
OUT=$(cd "$1" && pwd)
NPS_CAMPAIGN_FLY=0 scripts/nps_campaign.sh "$OUT"

q() { printf '%q' "$1"; }
envs="RUNS=$(q "${RUNS:-200}") SEED=$(q "${SEED:-1}") NPS_TIME_FACTOR=$(q "${NPS_TIME_FACTOR:-100}") NPS_IVY_PORT=$(q "${NPS_IVY_PORT:-23100}")"
[ -n "${CONTROLLERS:-}" ] && envs+=" CONTROLLERS=$(q "$CONTROLLERS")"
[ -n "${PAPARAZZI_HOME:-}" ] && envs+=" PAPARAZZI_HOME=$(q "$PAPARAZZI_HOME")"
cat >"$OUT/shard.sh" <<EOS
#!/usr/bin/env bash
set -eu
cd $(q "$PWD")
exec env $envs SHARD="\$((SLURM_ARRAY_TASK_ID - 1))/$SHARDS" JOBS=$CPUS NPS_CAMPAIGN_REPORT=0 scripts/nps_campaign.sh $(q "$OUT")
EOS
cat >"$OUT/report.sh" <<EOS
#!/usr/bin/env bash
set -eu
cd $(q "$PWD")
exec ${PYTHON:-/usr/bin/python3} tools/ppz/nps_campaign.py report $(q "$OUT") ${CONTROLLERS:+--controllers $(q "$CONTROLLERS")}
EOS
chmod +x "$OUT/shard.sh" "$OUT/report.sh"
slurm_sbatch_base "$PART" "$TIME"
array=$("${SB[@]}" --job-name nps_campaign --array "1-$SHARDS" --cpus-per-task "$CPUS" --requeue \
        --output "$OUT/shard_%a.log" "$OUT/shard.sh")
array=${array%%;*}
echo "nps_slurm: shards: job $array (array 1-$SHARDS, $CPUS CPUs each), rows in $OUT"
REP=("${SB[@]}" --job-name nps_campaign_report --dependency "afterok:$array" --kill-on-invalid-dep=yes
     --cpus-per-task 1 --output "$OUT/report.log")
[ "$WAIT" -eq 1 ] && REP+=(--wait)
rep=$("${REP[@]}" "$OUT/report.sh") || { echo "nps_slurm: report job failed (see $OUT/*.log)" >&2; exit 1; }
echo "nps_slurm: report: job ${rep%%;*} -> $OUT/summary.json"
