"""Runs one case in its folder and records the outcome; also tells a case's state from its folder.

A case folder holds case.json (what was run, every attempt), the driver's stdout.txt, stderr.txt,
summary.json and run.h5, run.restart while a driver with restart support runs, and failure.txt
when the last attempt failed. States: finished (summary.json, no failure.txt), failed (failure.txt),
unfinished (started, neither: killed with its worker, interrupted or still running), pending.
"""
import ctypes
import json
import os
import shutil
import signal
import subprocess
import sys
import time

PR_SET_PDEATHSIG = 1


def case_dir(out, name):
    return os.path.join(out, "cases", name)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def is_multilayer(summary):
    """A multi-layer run's summary (MultiLayerSpreading): per-layer arrays in `layers`, the whole bed in `bed`."""
    layers = summary.get("layers")
    return isinstance(layers, dict) and isinstance(layers.get("mass_fraction"), list) and \
        isinstance(summary.get("bed"), dict)


def headline(summary):
    """Where a case's summary.json keeps its mass_fraction and cv: the top level of a single spread,
    `bed` (the whole bed) of a multi-layer run."""
    return summary["bed"] if is_multilayer(summary) else summary


def write_json(path, value, sort_keys=False):
    """Atomic: a reader sees the old file or the new one, never half of one."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(value, f, indent=1, sort_keys=sort_keys)
        f.write("\n")
    os.replace(tmp, path)


def state(folder, args=None):
    """(state, changed): changed when the folder was run with other driver arguments than args."""
    record = read_json(os.path.join(folder, "case.json"))
    if not isinstance(record, dict):  # none, or not one Study wrote: the case starts afresh
        return "pending", False
    changed = args is not None and record.get("args") != args
    if os.path.exists(os.path.join(folder, "failure.txt")):
        return "failed", changed
    if isinstance(read_json(os.path.join(folder, "summary.json")), dict):
        return "finished", changed
    return "unfinished", changed


def failure_reason(folder):
    """The first line of failure.txt without its 'reason: ' label."""
    try:
        with open(os.path.join(folder, "failure.txt")) as f:
            return f.readline().strip().removeprefix("reason: ")
    except OSError:
        return ""


def last_lines(path, n=15):
    try:
        with open(path, errors="replace") as f:
            return f.read().splitlines()[-n:]
    except OSError:
        return []


def die_with(parent):
    """A preexec_fn for a child of process `parent` (a worker of the Study, a driver of its worker):
    the child gets SIGKILL when its parent dies, however the parent dies (SIGKILL included), so that no
    orphan goes on writing into a case folder that a rerun works in. Linux: prctl(PR_SET_PDEATHSIG);
    if the parent died before that took effect (the child now has another parent), the child ends at
    once. Elsewhere a no-op (a worker watches its parent instead: wait_for)."""
    def preexec():
        try:
            prctl = ctypes.CDLL(None, use_errno=True).prctl
        except AttributeError:  # not Linux
            return
        prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
        if os.getppid() != parent:
            os._exit(137)
    return preexec


def parent_gone(parent):
    """True once the process that started this one has died (this one was reparented)."""
    return os.getppid() != parent


def describe_exit(code):
    if code < 0:
        try:
            return f"killed by signal {-code} ({signal.Signals(-code).name})"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit code {code}"


def wait_for(driver, parent):
    """The driver's exit code. Should this worker's parent die (on Linux the worker then gets SIGKILL
    already), the driver is killed and the worker ends: a safety net where PR_SET_PDEATHSIG is missing."""
    while True:
        try:
            return driver.wait(timeout=0.5)
        except subprocess.TimeoutExpired:
            if parent is not None and parent_gone(parent):
                driver.kill()
                driver.wait()
                os._exit(137)


def run(entry, out, parent=None):
    """Runs one case entry of study.json; returns 0 when it finished (now or before), 1 otherwise.
    parent: the pid of the Study that started this worker (it ends with it), None for a SLURM task."""
    folder = case_dir(out, entry["name"])
    current, changed = state(folder, entry["args"])
    if current == "finished" and not changed:
        print(f"{entry['name']}: finished before; skipped")
        return 0
    restart = os.path.join(folder, "run.restart")
    resume = (current in ("failed", "unfinished") and not changed and entry.get("restart", False)
              and os.path.isfile(restart))
    record = read_json(os.path.join(folder, "case.json")) or {}
    attempts = record.get("attempts", []) if not changed else []
    if resume:
        for name in ("failure.txt", "summary.json"):
            if os.path.exists(os.path.join(folder, name)):
                os.remove(os.path.join(folder, name))
    else:
        shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder, exist_ok=True)
    command = [entry["driver"], "--out", folder, "--quiet"] + entry["args"]
    if resume:
        command += ["--restart", restart]
    attempt = {"started": time.strftime("%Y-%m-%dT%H:%M:%S"), "resumed": resume, "host": os.uname().nodename,
               "slurm_job": os.environ.get("SLURM_JOB_ID")}
    attempts.append(attempt)
    case_record = {k: entry[k] for k in ("index", "name", "driver", "factors", "args")}
    write_json(os.path.join(folder, "case.json"), dict(case_record, command=command, attempts=attempts))

    stop = {"signal": None}

    def forward(signum, _frame):
        stop["signal"] = signum
        if driver.poll() is None:
            driver.send_signal(signal.SIGTERM)

    start = time.monotonic()
    with open(os.path.join(folder, "stdout.txt"), "w") as so, open(os.path.join(folder, "stderr.txt"), "w") as se:
        driver = subprocess.Popen(command, stdout=so, stderr=se, preexec_fn=die_with(os.getpid()))
        signal.signal(signal.SIGTERM, forward)
        signal.signal(signal.SIGINT, forward)
        code = wait_for(driver, parent)
    attempt.update(seconds=round(time.monotonic() - start, 3), exit=code)
    write_json(os.path.join(folder, "case.json"), dict(case_record, command=command, attempts=attempts))

    summary = read_json(os.path.join(folder, "summary.json"))
    if code == 0 and isinstance(summary, dict):
        print(f"{entry['name']}: finished in {attempt['seconds']:.1f} s" + (" (resumed)" if resume else ""))
        return 0
    if stop["signal"] == signal.SIGINT:
        print(f"{entry['name']}: interrupted; left unfinished", file=sys.stderr)
        return 130
    reason = describe_exit(code) if code != 0 else "exit code 0 but no valid summary.json"
    if stop["signal"] == signal.SIGTERM:
        reason += " (the worker got SIGTERM: scancel, a time limit or a shutdown)"
    tail = last_lines(os.path.join(folder, "stderr.txt"))
    if resume and code > 0 and os.path.exists(restart):
        os.remove(restart)  # a restart that fails by itself is not tried again: the next attempt starts afresh
        reason += "; resumed from run.restart, which is now removed"
    with open(os.path.join(folder, "failure.txt"), "w") as f:
        f.write(f"reason: {reason}" + (f"; last stderr: {tail[-1]}" if tail else "") + "\n")
        f.write(f"command: {' '.join(command)}\n")
        f.write(f"started: {attempt['started']} on {attempt['host']}, ran {attempt['seconds']} s\n")
        f.write("last lines of stderr.txt:\n" + "".join(f"  {line}\n" for line in tail))
    print(f"{entry['name']}: FAILED: {reason}", file=sys.stderr)
    return 1
