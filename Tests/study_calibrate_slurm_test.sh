#!/usr/bin/env bash
# Study calibrate through a real single-node SLURM cluster started on this machine
# (scripts/slurm/start-local-cluster.sh): ParticleWallImpact's mu_s recovered from the rebound angle
# that mu_s = 0.0637 gives, each evaluation one job array of 2 seeds; every case run by SLURM.
# Exit code 77 (ctest: skipped) when the machine cannot host the cluster: not root, or no slurm-wlm/munge.
# usage: study_calibrate_slurm_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build_dir=$2
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "the local SLURM cluster needs root (munged as the munge user, slurmd as root)"
for tool in munged munge slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" > /dev/null || skip "$tool not installed (scripts/setup.sh installs slurm-wlm and munge)"
done

scratch=$build_dir/Tests/study/calibrate-slurm-cluster
out=$build_dir/Tests/study/calibrate-slurm
rm -rf "$scratch" "$out" "$out-known"
# Two free TCP ports for slurmctld and slurmd (another cluster may use SLURM's default 6817).
SLURM_LOCAL_PORT=$(/usr/bin/python3 "$source_dir/scripts/slurm/free_port_pair.py" 18817) || exit 1
export SLURM_LOCAL_PORT
trap '"$source_dir/scripts/slurm/stop-local-cluster.sh" "$scratch"' EXIT
code=0
"$source_dir/scripts/slurm/start-local-cluster.sh" "$scratch" || code=$?
[ $code -eq 3 ] && skip "this machine cannot host the local cluster (see the message above)"
[ $code -eq 0 ] || fail "start-local-cluster.sh failed (exit code $code); logs in $scratch"
export SLURM_CONF=$scratch/slurm.conf DPM_BUILD_DIR=$build_dir

impact=$build_dir/Drivers/SelfTests/ParticleWallImpact
"$impact" --out "$out-known" --quiet --angle 30 --mu-s 0.0637
target=$(/usr/bin/python3 -c "import json, sys; print(repr(json.load(open(sys.argv[1]))['rebound_angle_deg']))" \
  "$out-known/summary.json")
start=$(date +%s)
/usr/bin/python3 "$source_dir/Study/study.py" calibrate --driver ParticleWallImpact --vary mu-s --range 0.02:0.15 \
  --target "rebound_angle_deg=$target" --tolerance 0.05 --seeds 2 --set angle=30 --backend slurm --jobs 2 \
  --out "$out" || fail "the calibration on SLURM did not converge"
echo "calibration on SLURM: $(( $(date +%s) - start )) s"

/usr/bin/python3 - "$out" <<'PY' || fail "the calibration's record"
import json, os, sys
out = sys.argv[1]
record = json.load(open(os.path.join(out, "calibration.json")))
result = record["result"]
assert result["status"] == "converged", result
assert abs(result["value"] - 0.0637) <= result["uncertainty"] < 0.002, result
jobs = set()
for row in record["evaluations"]:
    for case in row["cases"]:
        attempts = json.load(open(os.path.join(out, "cases", case, "case.json")))["attempts"]
        assert len(attempts) == 1 and attempts[0]["slurm_job"], f"{case}: not run by SLURM"
        jobs.add(attempts[0]["slurm_job"])
submissions = open(os.path.join(out, "slurm", "jobs.txt")).read().splitlines()
assert len(submissions) == len(record["evaluations"]) - 1, submissions  # both ends in one array
assert len(jobs) == 2 * len(record["evaluations"]), jobs  # each array task is a job of its own
print(f"OK: mu-s = {result['value']} +- {result['uncertainty']:.3g} (known 0.0637), "
      f"{len(record['evaluations'])} evaluations in {len(submissions)} job arrays")
PY
