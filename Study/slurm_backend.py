"""Runs a study on a SLURM cluster: one job array, one case per array task. Each task runs
`study.py --run-case $SLURM_ARRAY_TASK_ID --cases FROZEN.json` on the node; the frozen case table
keeps the task numbers valid even if study.json is rewritten by a later call."""
import os
import shlex
import shutil
import subprocess
import sys
import time

import case_runner
from local_pool import STUDY_PY, Progress


class SlurmError(Exception):
    """sbatch or squeue failed: exit code 1."""


def array_spec(indices, limit=None):
    """[0, 1, 2, 5, 7, 8] -> '0-2,5,7-8' (with '%limit' to cap the tasks running at once)."""
    parts, start = [], None
    for i, index in enumerate(indices):
        if start is None:
            start = index
        if i + 1 == len(indices) or indices[i + 1] != index + 1:
            parts.append(str(start) if start == index else f"{start}-{index}")
            start = None
    return ",".join(parts) + (f"%{limit}" if limit else "")


def job_script(study_json, cases_file, indices, jobs, extra_options):
    """The sbatch script: directives first, then one line that runs the array task's case."""
    out = study_json["out"]
    threads = study_json["fixed"].get("threads", "1")
    lines = ["#!/bin/bash",
             f"#SBATCH --job-name=study-{study_json['name']}",
             f"#SBATCH --array={array_spec(indices, jobs)}",
             "#SBATCH --ntasks=1",
             f"#SBATCH --cpus-per-task={threads}",
             f"#SBATCH --output={os.path.join(out, 'slurm', 'logs', '%A_%a.out')}"]
    lines += [f"#SBATCH {option}" for option in extra_options]
    lines += ["# One case of the study per array task; its folder records the outcome (failure.txt if it fails).",
              f"exec {shlex.quote(sys.executable)} {shlex.quote(STUDY_PY)} --run-case \"$SLURM_ARRAY_TASK_ID\" "
              f"--cases {shlex.quote(cases_file)}", ""]
    return "\n".join(lines)


def submit(study_json, todo, jobs, extra_options):
    """Writes the frozen case table and the job script for the cases in todo, submits; returns the job id."""
    if shutil.which("sbatch") is None:
        raise SlurmError("sbatch not found on PATH: is this a SLURM login node? (use --scheduler local to run here)")
    slurm_dir = os.path.join(study_json["out"], "slurm")
    os.makedirs(os.path.join(slurm_dir, "logs"), exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    cases_file = os.path.join(slurm_dir, f"cases-{stamp}.json")
    script = os.path.join(slurm_dir, f"study-{stamp}.sbatch")
    case_runner.write_json(cases_file, study_json)
    with open(script, "w") as f:
        f.write(job_script(study_json, cases_file, [e["index"] for e in todo], jobs, extra_options))
    result = subprocess.run(["sbatch", "--parsable", script], capture_output=True, text=True)
    if result.returncode != 0:
        raise SlurmError(f"sbatch {script} failed (exit code {result.returncode}): {result.stderr.strip()}")
    job_id = result.stdout.strip().split(";")[0]
    with open(os.path.join(slurm_dir, "jobs.txt"), "a") as f:
        f.write(f"{job_id} {script} {len(todo)} tasks\n")
    print(f"study: submitted job {job_id} ({len(todo)} array tasks; script {script})")
    return job_id


def tasks_left(job_id):
    """The job's array tasks still queued or running, per squeue (0 once SLURM has forgotten the job)."""
    result = subprocess.run(["squeue", "-h", "-r", "-j", job_id, "-o", "%T"], capture_output=True, text=True)
    if result.returncode != 0:
        if "Invalid job id" in result.stderr:
            return 0
        raise SlurmError(f"squeue -j {job_id} failed (exit code {result.returncode}): {result.stderr.strip()}")
    return len([line for line in result.stdout.splitlines() if line.strip()])


def active_job(out):
    """The id of a job submitted for this study folder that SLURM still has queued or running, if any."""
    try:
        with open(os.path.join(out, "slurm", "jobs.txt")) as f:
            jobs = [line.split()[0] for line in f if line.strip()]
    except OSError:
        return None
    if shutil.which("squeue") is None:
        return None
    for job in reversed(jobs[-20:]):
        try:
            if tasks_left(job) > 0:
                return job
        except SlurmError:
            return None
    return None


def since_submission(folder, args, submitted):
    """The case's state, 'queued' while its folder still shows an attempt from before the submission."""
    try:
        fresh = os.path.getmtime(os.path.join(folder, "case.json")) >= submitted
    except OSError:
        fresh = False
    return case_runner.state(folder, args)[0] if fresh else "queued"


def wait(study_json, todo, job_id, poll_seconds=2.0):
    """Waits until no task of the job is queued or running, showing the progress of its cases."""
    out = study_json["out"]
    progress = Progress(len(todo), 1, [])
    submitted = time.time() - 1.0
    while True:
        left = tasks_left(job_id)
        states = [since_submission(case_runner.case_dir(out, e["name"]), e["args"], submitted) for e in todo]
        finished, failed = states.count("finished"), states.count("failed")
        running = states.count("unfinished")
        text = (f"study: job {job_id}: {finished}/{len(todo)} finished, {failed} failed, {running} running, "
                f"{left - running if left > running else 0} queued | {time.monotonic() - progress.start:.0f} s")
        progress.show(text)
        if left == 0:
            break
        time.sleep(poll_seconds)
    if progress.tty:
        print()
