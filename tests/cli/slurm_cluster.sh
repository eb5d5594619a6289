#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A real one-node Slurm cluster on this machine, for the sweep's tests
# (docs/studies.md): munged, slurmctld and slurmd on localhost,
# every file of theirs (config, state, spool, logs, pid files, munge's
# socket) in DIR, so that nothing outside it is touched and a second run
# starts clean.
#   slurm_cluster.sh start DIR   # prints the SLURM_CONF to export
#   slurm_cluster.sh stop DIR    # stops the three daemons by their pid files
# Needs root and Debian's slurm-wlm and munge.
set -euo pipefail
action=$1 dir=$(mkdir -p "$2" && cd "$2" && pwd)

stop() {
  for name in slurmd slurmctld munged; do
    local pidfile="$dir/$name.pid"
    [ -f "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid"
      for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
    fi
    rm -f "$pidfile"
  done
}

if [ "$action" = stop ]; then
  stop
  exit 0
fi
[ "$action" = start ] || { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm_cluster.sh: needs root" >&2; exit 1; }
for tool in munged slurmctld slurmd sbatch; do
  command -v $tool >/dev/null || { echo "slurm_cluster.sh: no $tool (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
stop  # what an earlier run may have left
rm -rf "$dir/state" "$dir/spool" "$dir/munge" "$dir"/*.log
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chown munge:munge "$dir/munge"
chmod 755 "$dir/munge"  # munged wants its socket's directory reachable by all

# munged with its own socket and pid file (beside any system munged).
runuser -u munge -- munged --socket="$dir/munge/socket" --pid-file="$dir/munge/munged.pid" \
  --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/seed"
for _ in $(seq 50); do [ -s "$dir/munge/munged.pid" ] && break; sleep 0.1; done
cp "$dir/munge/munged.pid" "$dir/munged.pid"
munge --socket="$dir/munge/socket" -n | unmunge --socket="$dir/munge/socket" >/dev/null

host=$(hostname -s)
# Ports of their own, so that a system Slurm is left alone.
ctld_port=${OVALDEM_SLURMCTLD_PORT:-16817}
slurmd_port=${OVALDEM_SLURMD_PORT:-16818}
cat > "$dir/slurm.conf" <<CONF
ClusterName=ovaldemtest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
MinJobAge=300
NodeName=$host CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld
slurmd
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && { echo "$SLURM_CONF"; exit 0; }
  sleep 0.2
done
echo "slurm_cluster.sh: the node did not come up (logs in $dir)" >&2
stop
exit 1
