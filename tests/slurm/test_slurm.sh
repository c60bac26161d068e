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
T=$(mktemp -d /tmp/smc_slurm.XXXXXX)
chmod 755 "$T"
stop() {
  for d in slurmd slurmctld munged; do
    [ -s "$T/$d.pid" ] && kill "$(cat "$T/$d.pid")" 2>/dev/null
  done
  for d in slurmd slurmctld munged; do # wait (bounded) until each is gone
    p=$(cat "$T/$d.pid" 2>/dev/null)
    i=0
    while [ -n "$p" ] && kill -0 "$p" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
  done
  rm -rf "$T"
}
trap stop EXIT
trap 'exit 1' INT TERM
die() {
  echo "FAIL: $*"
  for f in "$T"/*.log "$T"/work/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done
  exit 1
}

# munge: a 1 KiB random key, private socket.
dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$T/munge.key"
munged --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
       --log-file="$T/munged.log" --seed-file="$T/munge.seed" || die "munged did not start"

# Slurm: one node (this host, all its CPUs), private ports.
NODE=$(hostname -s)
BASE=$((20000 + ($$ % 5000) * 2))
mkdir -p "$T/state" "$T/spool"
cat > "$T/slurm.conf" <<EOF
ClusterName=smctest
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmctldPort=$BASE
SlurmdPort=$((BASE + 1))
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -i || die "slurmctld did not start"
slurmd || die "slurmd did not start"
i=0
until sinfo -h -o %t 2>/dev/null | grep -q idle; do
  i=$((i + 1))
  [ $i -le 300 ] || die "the node did not become idle in 30 s: $(sinfo 2>&1)"
  sleep 0.1
done

if [ "$MODE" = tune ]; then
  FB=$T/fakebuild
  mkdir -p "$FB/sw/sitl" "$T/tune"
  printf '#!/bin/sh\nexec %s %s "$@"\n' "$PY" "$SRC/tests/tools/fake_smc_mc.py" > "$FB/sw/sitl/smc_mc"
  chmod +x "$FB/sw/sitl/smc_mc"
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
