#!/usr/bin/env bash
# ctest SlurmShardedSweep: a one-node Slurm cluster on the loopback address (Debian's
# slurm-wlm and munge, as root, with its own config and state under a temporary folder) runs a
# 3-shard sweep through tools/scripts/slurm/submit.sh and the dependent merge job; the merged results
# must equal the unsharded sweep byte for byte. The daemons are stopped by their pids at the end.
#   bash tests/tools/cli/slurm_test.sh build/bin/bifurc
set -euo pipefail
bifurc="$(realpath "$1")"
cd "$(dirname "$0")/../../.."
fail() { echo "slurm_test: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (munged and slurmd run as root here); tools/setup.sh installs the packages"
for c in munged mungekey munge unmunge slurmctld slurmd sbatch sinfo squeue; do
  command -v "$c" >/dev/null || fail "$c not found (tools/setup.sh installs slurm-wlm and munge)"
done
tmp="$(mktemp -d /tmp/bifurc-slurm.XXXXXX)"
chmod 755 "$tmp"
# A pid file may outlive its daemon (a daemon that forks writes its parent's pid, or exits early),
# and the pid may by then belong to another program: signal it only while it is that daemon.
signal_daemon() {  # SIGNAL NAME
  local f="$tmp/$2.pid" pid
  [ -f "$f" ] || return 0
  pid="$(cat "$f")"
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$2" ] && kill "$1" "$pid" 2>/dev/null || true
}
stop() {
  for d in slurmd slurmctld munged; do signal_daemon -TERM "$d"; done
  sleep 1
  for d in slurmd slurmctld munged; do signal_daemon -KILL "$d"; done
  rm -rf "$tmp"
}
trap stop EXIT

# munge with its own key and socket.
mungekey -c -k "$tmp/munge.key" >/dev/null 2>&1 || fail "mungekey failed"
chmod 600 "$tmp/munge.key"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" || fail "munged did not start ($(cat "$tmp/munged.log" 2>/dev/null))"
munge -n --socket="$tmp/munge.sock" | unmunge --socket="$tmp/munge.sock" >/dev/null || fail "munge round trip failed"

# slurm.conf on free ports.
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1]); s.close()'; }
host="$(hostname -s)"
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=bifurctest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -c || fail "slurmctld did not start: $(tail -3 "$tmp/slurmctld.log" 2>/dev/null)"
slurmd || fail "slurmd did not start: $(tail -3 "$tmp/slurmd.log" 2>/dev/null)"
for _ in $(seq 1 60); do
  state="$(sinfo -h -o %t 2>/dev/null || true)"
  [ "$state" = "idle" ] && break
  sleep 1
done
[ "$state" = "idle" ] || fail "the node did not come up (sinfo: '$state'); $(tail -3 "$tmp/slurmctld.log")"

# The sweep: 3 anatomies x 2 thresholds, sharded by anatomy.
args=(scenarios/default.yaml --set scan.length_mm=40 --param pipeline.delta_bd_mm=6,12 --param seed=1..3)
"$bifurc" sweep "${args[@]}" --out "$tmp/whole" --quiet --no-figures || fail "the unsharded sweep failed"
tools/scripts/slurm/submit.sh --shards 3 --out "$tmp/cluster" --bifurc "$bifurc" -- "${args[@]}"
for _ in $(seq 1 600); do
  [ -f "$tmp/cluster/merged/result.json" ] && break
  if [ -z "$(squeue -h 2>/dev/null)" ] && [ ! -f "$tmp/cluster/merged/result.json" ]; then
    sleep 2
    [ -f "$tmp/cluster/merged/result.json" ] && break
    cat "$tmp"/cluster/slurm/*.log >&2 2>/dev/null || true
    fail "the jobs ended without a merged result"
  fi
  sleep 1
done
[ -f "$tmp/cluster/merged/result.json" ] || fail "timed out waiting for the merge job"
cmp "$tmp/whole/results.csv" "$tmp/cluster/merged/results.csv" || fail "merged results.csv differs from the unsharded sweep"
cmp "$tmp/whole/aggregate.csv" "$tmp/cluster/merged/aggregate.csv" || fail "merged aggregate.csv differs"
echo "slurm_test: 3 shards + merge on a one-node cluster equal the unsharded sweep"
