#!/usr/bin/env bash
# A run killed with SIGKILL and resumed from its restart file ends bit-identical to the run that
# was never stopped: same summary (timings aside) and the same final particle state in run.h5.
# usage: [RESTART_INTERVAL=S] run_restart.sh DRIVER OUTPUT_DIR [driver options...]
# RESTART_INTERVAL (simulated seconds between restart files, 0.008 by default): a longer one
# makes the first restart file, after which the run is killed, fall in a later phase.
set -euo pipefail
driver=$1 out=$2 interval=${RESTART_INTERVAL:-0.008}
shift 2
rm -rf "$out"
mkdir -p "$out"
"$driver" --quiet --restart-interval "$interval" --out "$out/straight" "$@"

"$driver" --quiet --restart-interval "$interval" --out "$out/killed" "$@" &
pid=$!
for _ in $(seq 1 600); do  # wait for the first restart file, then a little more
  [ -f "$out/killed/run.restart" ] && break
  sleep 0.1
done
sleep 1
if ! kill -9 "$pid" 2>/dev/null; then
  echo "the run finished before it could be killed: make the scene longer"
  exit 1
fi
wait "$pid" || true
[ -f "$out/killed/run.restart" ] || { echo "no restart file was written"; exit 1; }
[ ! -f "$out/killed/summary.json" ] || { echo "the killed run has a summary: it was not killed mid-run"; exit 1; }
/usr/bin/python3 -c "import h5py, sys; h5py.File(sys.argv[1], 'r')" "$out/killed/run.h5"  # valid after the kill

"$driver" --quiet --restart-interval "$interval" --out "$out/killed" --restart "$out/killed/run.restart" "$@"
/usr/bin/python3 "$(dirname "$0")/compare_summary.py" --rtol 0 --atol 0 "$out/straight/summary.json" \
  "$out/killed/summary.json"
/usr/bin/python3 - "$out/straight/run.h5" "$out/killed/run.h5" <<'PY'
import sys
import h5py
import numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
sa, sb = sorted(a["snapshots"]), sorted(b["snapshots"])
assert sa == sb, f"snapshots differ: {len(sa)} vs {len(sb)}"
for name in ("position", "velocity", "angular_velocity", "id"):
    x, y = a["snapshots"][sa[-1]][name][()], b["snapshots"][sb[-1]][name][()]
    assert x.shape == y.shape and np.array_equal(x, y), f"final {name} differs"
ea, eb = a["series/energy"][()], b["series/energy"][()]
assert ea.shape == eb.shape and np.array_equal(ea, eb), f"energy series differ: {ea.shape} vs {eb.shape}"
assert a.attrs["status"] == "finished" and b.attrs["status"] == "finished"
print(f"resumed run identical: {len(sa)} snapshots, {ea.shape[0]} energy rows, final state bit for bit")
PY
