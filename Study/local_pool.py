"""Runs a study's cases on this machine: N worker processes (`Study --run-case I`) at a time, with a
progress line. A failing case does not stop the others."""
import os
import signal
import subprocess
import sys
import time

import case_runner

STUDY_PY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "study.py")


def clock(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class Progress:
    """'study: 3/8 finished, 1 failed, 2 running, 2 to start | 0:01:10 elapsed, about 0:00:40 left'"""

    def __init__(self, total, jobs, typical_seconds):
        self.total, self.jobs, self.start = total, jobs, time.monotonic()
        self.durations, self.typical = [], typical_seconds
        self.tty = sys.stdout.isatty()
        self.last = ""

    def estimate_left(self, to_start, running_elapsed):
        known = self.durations or self.typical
        if not known:
            return None
        mean = sum(known) / len(known)
        work = to_start * mean + sum(max(mean - e, 0.05 * mean) for e in running_elapsed)
        return work / max(1, min(self.jobs, to_start + len(running_elapsed)))

    def line(self, finished, failed, to_start, running_elapsed):
        left = self.estimate_left(to_start, running_elapsed)
        text = (f"study: {finished}/{self.total} finished, {failed} failed, {len(running_elapsed)} running, "
                f"{to_start} to start | {clock(time.monotonic() - self.start)} elapsed, "
                + (f"about {clock(left)} left" if left is not None else "time left unknown yet"))
        return text

    def show(self, text, force=False):
        if self.tty:
            sys.stdout.write("\r\033[K" + text)
            sys.stdout.flush()
        elif (force and text != self.last) or text.split("|")[0] != self.last.split("|")[0]:
            print(text, flush=True)
        self.last = text

    def event(self, text):
        """A line about one case, above the progress line."""
        if self.tty:
            sys.stdout.write("\r\033[K")
        print(text, flush=True)


def run(study_json, out, jobs):
    """Runs every case of study.json that is not finished; returns (finished, failed, other) counts."""
    entries = study_json["cases"]
    todo, finished, typical = [], 0, []
    for entry in entries:
        folder = case_runner.case_dir(out, entry["name"])
        current, changed = case_runner.state(folder, entry["args"])
        if current == "finished" and not changed:
            finished += 1
            summary = case_runner.read_json(os.path.join(folder, "summary.json")) or {}
            if isinstance(summary.get("wall_seconds"), (int, float)):
                typical.append(summary["wall_seconds"])
        else:
            todo.append(entry)
    if finished:
        print(f"study: {finished} of {len(entries)} cases finished before; skipping them")
    log_dir = os.path.join(out, "logs")
    os.makedirs(log_dir, exist_ok=True)
    cases_file = os.path.join(out, "study.json")
    progress = Progress(len(entries), jobs, typical)
    running, failed = {}, 0
    interrupted = False

    def stop(_signum, _frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, stop)  # kill PID stops like Ctrl-C
    try:
        while todo or running:
            while todo and len(running) < jobs and not interrupted:
                entry = todo.pop(0)
                log = open(os.path.join(log_dir, entry["name"] + ".log"), "w")
                worker = subprocess.Popen([sys.executable, STUDY_PY, "--run-case", str(entry["index"]),
                                           "--cases", cases_file], stdout=log, stderr=subprocess.STDOUT,
                                          preexec_fn=case_runner.die_with(os.getpid()))  # dies with Study
                running[worker] = (entry, time.monotonic(), log)
            for worker in [w for w in running if w.poll() is not None]:
                entry, started, log = running.pop(worker)
                log.close()
                seconds = time.monotonic() - started
                folder = case_runner.case_dir(out, entry["name"])
                current, _ = case_runner.state(folder)
                if worker.returncode == 0 and current == "finished":
                    finished += 1
                    progress.durations.append(seconds)
                    summary = case_runner.read_json(os.path.join(folder, "summary.json")) or {}
                    mf = case_runner.headline(summary).get("mass_fraction")
                    progress.event(f"  finished {entry['name']} in {seconds:.1f} s"
                                   + (f" (MF {100 * mf:.2f} %)" if isinstance(mf, (int, float)) else ""))
                else:
                    failed += 1
                    reason = case_runner.failure_reason(folder) or \
                        f"worker {case_runner.describe_exit(worker.returncode)}, see {log.name}"
                    progress.event(f"  FAILED {entry['name']}: {reason}")
            now = time.monotonic()
            progress.show(progress.line(finished, failed, len(todo), [now - s for _, s, _ in running.values()]))
            if todo or running:
                time.sleep(0.25)
    except KeyboardInterrupt:
        interrupted = True
        progress.event("study: interrupted; waiting for the running cases to stop (they stay unfinished)")
        for worker in running:  # a terminal's Ctrl-C reached them already; a kill -INT of Study did not
            if worker.poll() is None:
                worker.send_signal(signal.SIGINT)
        for worker in running:
            worker.wait()
    progress.show(progress.line(finished, failed, len(todo), []), force=True)
    if progress.tty:
        print()
    return finished, failed, len(entries) - finished - failed
