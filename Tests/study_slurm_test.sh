#!/usr/bin/env bash
# The tiny study (4 cases) through a real single-node SLURM cluster started on this machine by
# scripts/slurm/start-local-cluster.sh: first the two mu_s = 0.1 cases with --wait, then the whole
# study without --wait (only the two others are submitted), waiting on squeue here, then collect.
# Exit code 77 (ctest: skipped) when the machine cannot host the cluster: not root, or no slurm-wlm/munge.
# usage: study_slurm_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build_dir=$2
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "the local SLURM cluster needs root (munged as the munge user, slurmd as root)"
for tool in munged munge slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" > /dev/null || skip "$tool not installed (scripts/setup.sh installs slurm-wlm and munge)"
done

scratch=$build_dir/Tests/study/slurm-cluster
out=$build_dir/Tests/study/slurm-tiny
rm -rf "$scratch" "$out"
# Two free TCP ports for slurmctld and slurmd (another cluster may use SLURM's default 6817).
SLURM_LOCAL_PORT=$(/usr/bin/python3 "$source_dir/scripts/slurm/free_port_pair.py" 17817) || exit 1
export SLURM_LOCAL_PORT
trap '"$source_dir/scripts/slurm/stop-local-cluster.sh" "$scratch"' EXIT
start=$(date +%s%3N)
code=0
"$source_dir/scripts/slurm/start-local-cluster.sh" "$scratch" || code=$?
[ $code -eq 3 ] && skip "this machine cannot host the local cluster (see the message above)"
[ $code -eq 0 ] || fail "start-local-cluster.sh failed (exit code $code); logs in $scratch"
export SLURM_CONF=$scratch/slurm.conf
echo "cluster up in $(( ($(date +%s%3N) - start) / 1000 )) s"

study=(/usr/bin/python3 "$source_dir/Study/study.py" --preset tiny --out "$out" --scheduler slurm)
export DPM_BUILD_DIR=$build_dir
start=$(date +%s%3N)
"${study[@]}" --select mu-s=0.1 --wait --jobs 2 || fail "the --wait submission did not finish both cases"
echo "two cases with --wait: $(( ($(date +%s%3N) - start) / 1000 )) s"
grep -c '^[0-9]*,.*,finished,' "$out/results.csv" | grep -qx 2 || fail "results.csv: not 2 finished cases"

start=$(date +%s%3N)
submitted=$("${study[@]}" --jobs 2)
echo "$submitted"
job=$(echo "$submitted" | sed -n 's/^study: submitted job \([0-9]*\) (2 array tasks.*/\1/p')
[ -n "$job" ] || fail "the second submission should be one job of 2 array tasks (the finished cases skipped)"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2> /dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$job" 2> /dev/null)" ] || fail "job $job still queued after 10 minutes"
echo "two cases without --wait: $(( ($(date +%s%3N) - start) / 1000 )) s"
/usr/bin/python3 "$source_dir/Study/study.py" collect --out "$out" || fail "collect failed"

/usr/bin/python3 - "$out" <<'EOF' || fail "the collected results"
import csv, json, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
assert [r["status"] for r in rows] == ["finished"] * 4, [r["status"] for r in rows]
jobs = set()
for r in rows:
    case = json.load(open(os.path.join(out, "cases", r["case"], "case.json")))
    assert len(case["attempts"]) == 1 and case["attempts"][0]["slurm_job"], f"{r['case']}: not run by SLURM"
    jobs.add(case["attempts"][0]["slurm_job"])
    summary = json.load(open(os.path.join(out, "cases", r["case"], "summary.json")))
    assert float(r["mass_fraction"]) == summary["mass_fraction"] > 0, r["case"]
assert len(jobs) == 4, jobs  # each array task is a job of its own
logs = os.listdir(os.path.join(out, "slurm", "logs"))
assert len(logs) == 4, logs
scripts = sorted(f for f in os.listdir(os.path.join(out, "slurm")) if f.endswith(".sbatch"))
arrays = [next(l for l in open(os.path.join(out, "slurm", s)) if "--array=" in l).strip() for s in scripts]
assert arrays == ["#SBATCH --array=0-1%2", "#SBATCH --array=2-3%2"], arrays
print("OK:", ", ".join(f"{r['case']} MF {100 * float(r['mass_fraction']):.2f} %" for r in rows))
EOF
