#!/usr/bin/env bash
# Randomized, paired NPS campaign of the free-flight airframe (make nps-campaign).
#
#   scripts/nps_campaign.sh [OUT_DIR]        (default out/nps_campaign)
#
# RUNS (200), SEED (1), CONTROLLERS (SMC-family law names of enum smc_law and
# the stock int_quat, int_quat_i, indi_simple, indi (full INDI); default: every SMC-family law
# and the stock controllers; any of them may end in _tuned: the gains of
# conf/nps_tuned.json, written by tools/ppz/nps_tune.py; indi_simple_eq_ismc, indi_simple_eq_smc_dob:
# INDI-simple with the linear gains equivalent to ismc's or smc_dob's tuned ones), JOBS (flights at once, default the number of
# cores), SHARD (K/M: this job flies the runs r with r % M == K; Slurm:
# SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set), NPS_TIME_FACTOR (100),
# NPS_IVY_PORT (23100: the first of the Ivy ports, one per flight at once),
# NOMINAL=1 (every run the undisturbed vehicle: no draw).
# One NPS build per controller: the SMC-family laws fly smc_ardrone2's own
# simsitl (make ppz-build), the law chosen at run time; each stock controller
# gets one variant (scripts/nps_variants.py), built when missing or changed.
# Then tools/ppz/nps_campaign.py flies (streaming rows, resumable) and
# reports (OUT_DIR/summary.json, summary.md, plots). NPS_CAMPAIGN_REPORT=0
# flies only (shards; the report then merges every shard's rows);
# NPS_CAMPAIGN_FLY=0 builds only. On a Slurm cluster: scripts/nps_slurm.sh.
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$SRC/out/nps_campaign}
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
PYTHON=${PYTHON:-/usr/bin/python3}
RUNS=${RUNS:-200}
SEED=${SEED:-1}
. "$SRC/scripts/nps_builds.sh"
CONTROLLERS=${CONTROLLERS:-$(nps_law_names) indi_simple int_quat_i}
JOBS=${JOBS:-$(nproc)}
NPS_TIME_FACTOR=${NPS_TIME_FACTOR:-100}
SHARD=${SHARD:-}
if [ -z "$SHARD" ] && [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  # Slurm numbers array tasks from 1 (nps_slurm.sh: --array 1-N), shards from 0
  SHARD="$((SLURM_ARRAY_TASK_ID - 1))/${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT unset}"
fi

# NAME_tuned flies NAME's build with the gains of conf/nps_tuned.json (tools/ppz/nps_tune.py)
stock=() bases=()
for c in $CONTROLLERS; do
  b=${c%_tuned}
  case $b in indi_simple_eq_*) b=indi_simple ;; esac   # INDI-simple with a law's equivalent gains
  bases+=("$b")
  if nps_is_stock "$b"; then stock+=("smc_ardrone2_nps_$b"); else nps_law_number "$b" >/dev/null; fi
done
export PPZ_EXTRA_AIRCRAFTS="$(printf '%s\n' "${stock[@]}" | sort -u | tr '\n' ' ')"
. "$SRC/scripts/ppz_env.sh"
[ -x "$PAPARAZZI_HOME/var/aircrafts/smc_ardrone2/nps/simsitl" ] || {
  echo "nps_campaign: no NPS build of smc_ardrone2 in $PAPARAZZI_HOME: run make ppz-build first" >&2; exit 1; }
nps_build_stock "$SRC/conf/airframes/smc_ardrone2.xml" "$OUT/build.log" $(printf '%s\n' "${bases[@]}" | sort -u)

[ "${NPS_CAMPAIGN_FLY:-1}" != 0 ] || exit 0    # builds only (scripts/nps_slurm.sh)
args=(--runs "$RUNS" --seed "$SEED" --controllers "$CONTROLLERS" --jobs "$JOBS" --time-factor "$NPS_TIME_FACTOR")
[ "${NOMINAL:-0}" = 0 ] || args+=(--nominal)   # the undisturbed vehicle (docs/PAPARAZZI.md 11)
# each shard on its own Ivy ports: shards may share a node
if [ -n "$SHARD" ]; then
  args+=(--shard "$SHARD" --ivy-port $(( ${NPS_IVY_PORT:-23100} + ${SHARD%%/*} * JOBS )))
else
  args+=(--ivy-port "${NPS_IVY_PORT:-23100}")
fi
"$PYTHON" "$SRC/tools/ppz/nps_campaign.py" fly "$OUT" "${args[@]}"
if [ "${NPS_CAMPAIGN_REPORT:-1}" != 0 ]; then
  "$PYTHON" "$SRC/tools/ppz/nps_campaign.py" report "$OUT" --controllers "$CONTROLLERS"
fi
