#!/usr/bin/env bash
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# scripts/mc_slurm.sh on a real single-node Slurm started here on localhost
# (munged, slurmctld, slurmd with a generated slurm.conf, private ports, all
# state in a temporary directory), stopped by their pid files at the end,
# also on failure. A 4-shard campaign and its afterok merge job must give
# the bytes of the same campaign run locally by one smc_mc.
# Needs the Debian packages slurm-wlm and munge (scripts/install_deps.sh);
# where Slurm is absent, exclude it: ctest -LE slurm.
# MODE tune: scripts/tune_slurm.sh instead, with a stand-in smc_mc
# (tests/tools/fake_smc_mc.py run by PYTHON): one array task per law and the
# afterany merge job must leave the feasible law's section in sections.ini
# and the infeasible one's out.
# usage: test_slurm.sh SOURCE_DIR BUILD_DIR [mc|tune [PYTHON]]
set -u
SRC=$1
BUILD=$2
MODE=${3:-mc}
PY=${4:-python3}
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || { echo "FAIL: $b not found: install slurm-wlm and munge (scripts/install_deps.sh) or exclude with ctest -LE slurm"; exit 1; }
done
. "$(dirname "$0")/slurm_local.sh"   # T, stop, die; munged, slurmctld, slurmd up

if [ "$MODE" = tune ]; then
  FB=$T/fakebuild
  mkdir -p "$FB/sw/sitl" "$T/tune"
  printf '#!/bin/sh\nexec %s %s "$@"\n' "$PY" "$SRC/tests/tools/fake_smc_mc.py" > "$FB/sw/sitl/smc_mc"
  chmod +x "$FB/sw/sitl/smc_mc"
  ln -s "$BUILD/sw/sitl/smc_sitl" "$FB/sw/sitl/smc_sitl" # the tuner's facts (smc_sitl --describe, tools/sitl_facts.py)
  export PYTHON=$PY FAKE_MODE=chatter FAKE_BAD_LAWS=pid TUNE_FAULTS=""
  export TUNE_ARGS="--train-runs 2 --stress-runs 1 --scales 0.02 --stress-scales 0.02 --start-tries 1"
  rc=0
  timeout 180 "$SRC/scripts/tune_slurm.sh" -b "$FB" -o "$T/tune" -e 4 -c 1 -W -- smc pid \
          > "$T/tune_slurm.log" 2>&1 || rc=$?
  # exit 1: pid ended infeasible, as arranged; anything else is a failure
  [ $rc -eq 1 ] || die "tune_slurm.sh exit $rc (expected 1: pid infeasible): $(cat "$T/tune_slurm.log")"
  grep -q '^\[law.smc\]' "$T/tune/sections.ini" || die "smc's feasible section not merged"
  grep -q '^\[law.pid\]' "$T/tune/sections.ini" && die "pid's infeasible section merged"
  [ -s "$T/tune/mc_tuned.ini" ] && [ -s "$T/tune/smc.state.json" ] || die "no campaign file or state"
  echo "ok: 2 Slurm tuning tasks + afterany merge: smc merged, infeasible pid left out"
  exit 0
fi

# The campaign locally, then on Slurm (4 shards + merge), bounded wait.
CAMPAIGN=(--scenario "$SRC/conf/sitl/mc_paper.ini" --set run.duration=2 --set mc.laws=ntsmc,pid,indi
          --runs 40 --seed 11)
"$BUILD/sw/sitl/smc_mc" "${CAMPAIGN[@]}" --jobs 2 --out "$T/local.csv" >/dev/null || die "local campaign"
mkdir -p "$T/work"
timeout 180 "$SRC/scripts/mc_slurm.sh" -b "$BUILD" -n 4 -c 1 -w "$T/work" -W -- "${CAMPAIGN[@]}" \
        --out "$T/slurm.csv" || die "mc_slurm.sh failed or did not finish in 180 s"
[ -f "$T/slurm.csv" ] || die "no merged file"
cmp -s "$T/local.csv" "$T/slurm.csv" || die "merged CSV from Slurm differs from the local campaign"
for k in 1 2 3 4; do
  [ -s "$T/work/part_$k.csv.meta" ] || die "shard $k wrote no part"
done
echo "ok: 4 Slurm shards + afterok merge = local campaign ($(wc -l < "$T/slurm.csv") lines)"
