#!/usr/bin/env bash
# A single-node Slurm on this machine, all in one folder: its own munge key and munged, slurmctld
# and slurmd on loopback ports. For trying tools/slurm/ and for the Slurm test (docs/slurm.md).
#
#   tools/slurm/local-slurm.sh start DIR    starts it; prints `export SLURM_CONF=DIR/slurm.conf`
#   tools/slurm/local-slurm.sh stop DIR     stops what start started (DIR is kept)
#
# Needs root (slurmd runs jobs as their user) and Debian's slurmctld, slurmd, slurm-client and
# munge (tools/install-deps.sh). VELOS_SLURM_PORT (default 16817) and the next port are used.
# Exit status: 0 started, 2 bad use, 3 Slurm cannot start here (the reason on stderr).
set -euo pipefail

fail() { echo "local-slurm: $*" >&2; exit "${2:-2}"; }
[ $# -eq 2 ] || fail "usage: local-slurm.sh start|stop DIR"
action=$1 dir=$2

stop() {
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

case "$action" in
  stop) stop; exit 0 ;;
  start) ;;
  *) fail "unknown action $action: start or stop" ;;
esac

[ "$(id -u)" -eq 0 ] || fail "needs root: slurmd starts jobs as their user" 3
for b in munged munge slurmctld slurmd sbatch sinfo; do
  command -v "$b" >/dev/null || fail "$b not found: run tools/install-deps.sh" 3
done
port=${VELOS_SLURM_PORT:-16817}
for p in "$port" "$((port + 1))"; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then fail "port $p is in use: set VELOS_SLURM_PORT" 3; fi
done

mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 700 "$dir/munge"
trap 'stop' ERR
if [ ! -f "$dir/munge/munge.key" ]; then
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
fi
munged --force --socket="$dir/munge/munge.sock" --key-file="$dir/munge/munge.key" \
  --log-file="$dir/log/munged.log" --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" ||
  fail "munged did not start ($dir/log/munged.log)" 3

node=$(hostname -s)
cat > "$dir/slurm.conf" <<CONF
# Written by tools/slurm/local-slurm.sh: one node, this machine, loopback only.
ClusterName=velos-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start ($dir/log/slurmctld.log)" 3
slurmd -f "$SLURM_CONF" || fail "slurmd did not start ($dir/log/slurmd.log)" 3
for _ in $(seq 1 100); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
if [ "$state" != "idle" ]; then
  stop
  fail "the node did not come up within 20 s (state '${state}'; $dir/log/slurmd.log)" 3
fi
trap - ERR
echo "export SLURM_CONF=$SLURM_CONF"
