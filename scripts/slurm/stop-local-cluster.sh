#!/usr/bin/env bash
# Stops what scripts/slurm/start-local-cluster.sh SCRATCH_DIR started: slurmd, slurmctld and, if
# it was started there, munged; each by the PID in its pid file.
#   usage: scripts/slurm/stop-local-cluster.sh SCRATCH_DIR
set -uo pipefail
dir=${1:?usage: stop-local-cluster.sh SCRATCH_DIR}
for daemon in slurmd slurmctld munged; do
  pidfile=$dir/$daemon.pid
  [ -f "$pidfile" ] || continue
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2> /dev/null; then
    kill "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2> /dev/null && kill -9 "$pid"
    echo "stop-local-cluster: stopped $daemon ($pid)"
  fi
  rm -f "$pidfile"
done
