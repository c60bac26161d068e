#!/usr/bin/env bash
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# scripts/nps_slurm.sh on a real single-node Slurm started here
# (slurm_local.sh): a 2-run NPS campaign of smc_dob and ntsmc in 2 shards
# plus the afterok report job must record, flight for flight, the same
# metrics as the same campaign flown locally by one nps_campaign.py (the
# simulator's records do not depend on what runs beside them), and its
# summary.json must count every flight. Skipped (77) without make ppz-build.
# usage: test_nps_slurm.sh SOURCE_DIR
set -u
SRC=$1
PH=${PAPARAZZI_HOME:-$SRC/build-ppz/paparazzi}
[ -x "$PH/var/aircrafts/smc_ardrone2/nps/simsitl" ] || { echo "SKIP: no NPS build (make ppz-build)"; exit 77; }
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || { echo "FAIL: $b not found: install slurm-wlm and munge (scripts/install_deps.sh) or exclude with ctest -LE slurm"; exit 1; }
done
. "$(dirname "$0")/slurm_local.sh"
# Ivy ports of their own: a campaign may be flying beside the test
export PAPARAZZI_HOME=$PH RUNS=2 SEED=5 CONTROLLERS="smc_dob ntsmc" NPS_IVY_PORT=24100
PY=/usr/bin/python3
# the local campaign (ports apart from the shards')
$PY "$SRC/tools/ppz/nps_campaign.py" fly "$T/local" --runs 2 --seed 5 --controllers "$CONTROLLERS" \
    --jobs 2 --ivy-port 24900 >"$T/local.log" 2>&1 || die "local campaign"
timeout 500 "$SRC/scripts/nps_slurm.sh" -n 2 -c 1 -W "$T/work" >"$T/submit.log" 2>&1 ||
  die "nps_slurm.sh failed or did not finish in 500 s: $(tail -5 "$T/submit.log")"
$PY - "$T/local" "$T/work" <<'PY' || die "Slurm campaign differs from the local one"
import glob, json, sys
def rows(d):
    out = {}
    for p in glob.glob(d + "/rows*.jsonl"):
        for line in open(p):
            r = json.loads(line)
            for k in ("wall_s", "cpu_s", "invocation", "t_done"):   # when, not what
                r.pop(k)
            out[(r["run"], r["controller"])] = r
    return out
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == 4 and set(a) == set(b), (sorted(a), sorted(b))
for k in a:
    assert a[k] == b[k], (k, a[k], b[k])
s = json.load(open(sys.argv[2] + "/summary.json"))
assert sum(c["flights"] for c in s["controllers"].values()) == 4, s["controllers"]
assert len(glob.glob(sys.argv[2] + "/rows.*.jsonl")) == 2, "one rows file per shard"
print("ok: 2 Slurm shards + afterok report = local campaign (4 flights, every metric equal)")
PY
