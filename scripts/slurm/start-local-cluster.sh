#!/usr/bin/env bash
# Starts a single-node SLURM cluster on this machine, by hand (no systemd), for tests and trials:
# munged (unless one already answers), then slurmctld and slurmd with a slurm.conf in a scratch
# folder. Needs root and Debian's slurm-wlm and munge packages (exit code 3 when the machine lacks them).
#   usage: scripts/slurm/start-local-cluster.sh SCRATCH_DIR      then: export SLURM_CONF=SCRATCH_DIR/slurm.conf
# Stop it with scripts/slurm/stop-local-cluster.sh SCRATCH_DIR. Ports: $SLURM_LOCAL_PORT (default 6817)
# for slurmctld and the next one for slurmd.
set -euo pipefail
dir=${1:?usage: start-local-cluster.sh SCRATCH_DIR}
port=${SLURM_LOCAL_PORT:-6817}
for tool in munged munge unmunge slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || { echo "start-local-cluster: $tool not found (apt-get install slurm-wlm munge)" >&2; exit 3; }
done
[ "$(id -u)" -eq 0 ] || { echo "start-local-cluster: needs root (munged runs as the munge user, slurmd as root)" >&2; exit 3; }
getent hosts "$(hostname -s)" > /dev/null ||
  { echo "start-local-cluster: the host name $(hostname -s) does not resolve (add it to /etc/hosts)" >&2; exit 3; }
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
if [ -f "$dir/slurmctld.pid" ] && kill -0 "$(cat "$dir/slurmctld.pid")" 2> /dev/null; then
  echo "start-local-cluster: a cluster from $dir is running already; stop it first" >&2; exit 1
fi
rm -rf "$dir/state" "$dir/spool"
mkdir -p "$dir/state" "$dir/spool"

# munge: the key (1024 random bytes, owner munge, mode 400) if there is none, then the daemon.
if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  fi
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge && chmod 755 /run/munge
  su -s /bin/sh munge -c "munged --pid-file=/run/munge/munged.pid"
  for _ in $(seq 50); do munge -n 2> /dev/null | unmunge > /dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge > /dev/null || { echo "start-local-cluster: munged does not answer" >&2; exit 1; }
  cp /run/munge/munged.pid "$dir/munged.pid"  # started here: stop-local-cluster.sh stops it
fi

host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(free -m | awk '/^Mem:/ {print $2}') * 9 / 10 ))
cat > "$dir/slurm.conf" <<CONF
# A one-node cluster on localhost (written by scripts/slurm/start-local-cluster.sh)
ClusterName=powderdpm-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MaxArraySize=10001
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  state=$(sinfo -h -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" != idle ]; then
  echo "start-local-cluster: the node is '${state:-not reporting}', not idle; logs in $dir" >&2
  tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
  exit 1
fi
echo "start-local-cluster: node $host idle ($cpus CPUs); export SLURM_CONF=$SLURM_CONF"
