# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# A single-node Slurm on localhost for the Slurm tests (sourced): munged,
# slurmctld and slurmd with a generated slurm.conf, private ports, all state
# in the temporary directory T, stopped by their pid files on exit (also on
# failure). Defines T, stop and die; SLURM_CONF is exported.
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

