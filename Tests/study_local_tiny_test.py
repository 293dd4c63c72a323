#!/usr/bin/python3
"""The tiny study (Study/presets/tiny.ini: 4 cases of the tiny BladeSpreading scene) run
locally with 2 jobs; one case's driver is killed with SIGKILL half-way (after 2.5 s of its CPU
time; a whole run takes about 6-8 s), the rerun completes it (from run.restart if the driver offers
--restart, else afresh), and its summary.json must equal that of an uninterrupted run of the same
case, timings, the output folder and restart bookkeeping aside. Then the collected table is checked.
usage: study_local_tiny_test.py SOURCE_DIR BUILD_DIR"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_summary import flatten  # noqa: E402  (one flattening for every summary comparison)
from driver_process import find_driver  # noqa: E402

SOURCE, BUILD = (os.path.abspath(a) for a in sys.argv[1:3])
OUT = os.path.join(BUILD, "Tests", "study", "local-tiny")
STUDY = [sys.executable, os.path.join(SOURCE, "Study", "study.py"), "--preset", "tiny", "--out", OUT]
ENV = dict(os.environ, DPM_BUILD_DIR=BUILD)
TARGET = "mu-s0.1_mu-r0.005"
SKIPPED = {"wall_seconds", "particle_steps_per_second", "parameters.out"}


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


def load_json(path):
    with open(path) as f:
        return json.load(f)


def driver_pid(folder, timeout=120.0):
    pid = find_driver(folder, timeout)
    if pid is None:
        check(False, f"no driver started for {folder}")
    return pid


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    folder = os.path.join(OUT, "cases", TARGET)
    start = time.monotonic()
    first = subprocess.Popen(STUDY + ["--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             env=ENV)
    pid = driver_pid(folder)
    while cpu_seconds(pid) < 2.5:
        time.sleep(0.05)
    check(not os.path.exists(os.path.join(folder, "summary.json")), "the case finished before it was killed")
    os.kill(pid, signal.SIGKILL)
    print(f"killed the driver of {TARGET} (pid {pid}) after 2.5 s of CPU time; "
          f"run.restart {'exists' if os.path.exists(os.path.join(folder, 'run.restart')) else 'does not exist'}")
    output, _ = first.communicate(timeout=600)
    print(output)
    print(f"first run: {time.monotonic() - start:.1f} s, exit code {first.returncode}")
    check(first.returncode == 1, "a study with a failed case must exit with 1")
    check(f"FAILED {TARGET}: killed by signal 9 (SIGKILL)" in output, "the killed case is reported")
    check("3/4 finished, 1 failed" in output, "the other three cases finish")
    with open(os.path.join(folder, "failure.txt")) as f:
        check("reason: killed by signal 9" in f.read(), "failure.txt gives the reason")
    others = {name: os.path.getmtime(os.path.join(OUT, "cases", name, "summary.json"))
              for name in os.listdir(os.path.join(OUT, "cases")) if name != TARGET}

    # The rerun, and beside it an uninterrupted run of the same case with the same arguments.
    args = load_json(os.path.join(folder, "case.json"))["args"]
    reference = os.path.join(OUT, "reference", TARGET)
    driver = os.path.join(BUILD, "Drivers", "Spreading", "BladeSpreading")
    start = time.monotonic()
    uninterrupted = subprocess.Popen([driver, "--out", reference, "--quiet"] + args, stdout=subprocess.DEVNULL)
    second = subprocess.run(STUDY + ["--jobs", "2"], capture_output=True, text=True, env=ENV, timeout=600)
    print(second.stdout + second.stderr)
    check(uninterrupted.wait(timeout=600) == 0, "the uninterrupted reference run failed")
    print(f"rerun and reference: {time.monotonic() - start:.1f} s, exit code {second.returncode}")
    check(second.returncode == 0, "the rerun completes the study")
    check("3 of 4 cases finished before; skipping them" in second.stdout, "the rerun skips finished cases")
    for name, mtime in others.items():
        check(os.path.getmtime(os.path.join(OUT, "cases", name, "summary.json")) == mtime, f"{name} was rerun")
    attempts = load_json(os.path.join(folder, "case.json"))["attempts"]
    check(len(attempts) == 2, "the killed case ran twice")
    print(f"the second attempt {'resumed from run.restart' if attempts[1]['resumed'] else 'started afresh'}")

    got = flatten(load_json(os.path.join(folder, "summary.json")))
    expected = flatten(load_json(os.path.join(reference, "summary.json")))
    keys = {k for k in set(got) | set(expected) if k not in SKIPPED and "restart" not in k}
    differ = sorted(k for k in keys if got.get(k, "missing") != expected.get(k, "missing"))
    for k in differ:
        print(f"  {k}: {got.get(k, 'missing')!r} (resumed) != {expected.get(k, 'missing')!r} (uninterrupted)")
    check(not differ, f"{len(differ)} of {len(keys)} summary values differ")
    print(f"the resumed case's summary equals the uninterrupted run's: {len(keys)} values, exactly")

    with open(os.path.join(OUT, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    check([r["status"] for r in rows] == ["finished"] * 4, "results.csv: four finished cases")
    check(sorted(r["case"] for r in rows) == sorted(list(others) + [TARGET]), "results.csv: the case names")
    for r in rows:
        summary = load_json(os.path.join(OUT, "cases", r["case"], "summary.json"))
        check(float(r["mass_fraction"]) == summary["mass_fraction"], f"{r['case']}: MF in results.csv")
        check(float(r["mu-s"]) == summary["parameters"]["mu-s"], f"{r['case']}: mu-s in results.csv")
        retained = [float(r[c]) for c in r if c.startswith("retained_")]
        check(retained == summary["retained_fraction_by_class"], f"{r['case']}: retained PSD in results.csv")
    import h5py
    with h5py.File(os.path.join(OUT, "results.h5")) as f:
        check(list(f["cases/mass_fraction"][:]) == [float(r["mass_fraction"]) for r in rows], "results.h5: MF")
        check(f["cases/retained_fraction_by_class"].shape == (4, 10), "results.h5: retained PSD")
    figure = os.path.join(OUT, "figures", "mf_maps_blade.png")
    check(os.path.getsize(figure) > 10000, "the MF map figure")
    print("OK: " + ", ".join(f"{r['case']} MF {100 * float(r['mass_fraction']):.2f} %" for r in rows))


if __name__ == "__main__":
    main()
