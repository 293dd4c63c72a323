#!/usr/bin/python3
"""One run owns its --out folder. A folder holding an earlier run is refused (exit 2, its files
untouched) unless --overwrite (which removes that run's files first, an old run.restart included)
or --restart from that folder's own restart file; a second run into a folder that a live run
holds is refused before it opens any file, and the first run finishes with a valid run.h5.

usage: output_folder_test.py BIN_DIR OUT_DIR"""
import os
import shutil
import subprocess
import sys
import time

import h5py

bin_dir, out = sys.argv[1:3]
ball = os.path.join(bin_dir, "Examples", "BouncingBall")
pour = os.path.join(bin_dir, "Examples", "PouringOntoPlate")
POUR = ["--width", "0.3e-3", "--powder-volume", "0.008e-9", "--pour-rate", "2e-9", "--pour-height", "0.3e-3",
        "--mu-s", "0.5", "--mu-r", "0.1", "--time-max", "0.03"]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


def run(binary, folder, *args):
    return subprocess.run([binary, "--quiet", "--out", folder, *args], capture_output=True, text=True)


def check(ok, what):
    if not ok:
        print("FAILED:", what)
        sys.exit(1)
    print("ok ", what)


# an earlier run is refused, and left as it was
first = os.path.join(out, "earlier")
check(run(ball, first, "--time-max", "0.01", "--restart-interval", "0.005").returncode == 0, "first run")
before = {name: os.path.getmtime(os.path.join(first, name)) for name in ("summary.json", "run.h5", "run.restart")}
again = run(ball, first, "--time-max", "0.01")
check(again.returncode == 2 and "--out" in again.stderr and "holds an earlier run" in again.stderr
      and "--overwrite" in again.stderr, f"a second run into the folder is refused: {again.stderr.strip()}")
check(before == {name: os.path.getmtime(os.path.join(first, name)) for name in before}, "its files are untouched")

# --overwrite replaces it: the old run.restart does not survive a run without restarts
over = run(ball, first, "--time-max", "0.01", "--overwrite")
check(over.returncode == 0, f"--overwrite runs: {over.stderr.strip()}")
check(not os.path.exists(os.path.join(first, "run.restart")), "the earlier run's run.restart is gone")

# a restart file resumes only in its own folder
other = os.path.join(out, "other")
moved = run(ball, other, "--time-max", "0.01", "--restart", os.path.join(first, "run.restart"))
check(moved.returncode == 2 and not os.path.exists(other), f"no restart file: refused, no folder left: {moved.stderr.strip()}")
check(run(ball, first, "--time-max", "0.01", "--restart-interval", "0.005", "--overwrite").returncode == 0, "rerun")
shutil.copytree(first, other)
os.remove(os.path.join(other, "run.restart"))
resumed = run(ball, other, "--time-max", "0.01", "--restart-interval", "0.005", "--restart",
              os.path.join(first, "run.restart"))
check(resumed.returncode == 2 and "--restart" in resumed.stderr and "own folder" in resumed.stderr,
      f"a restart beside another run's run.h5 is refused: {resumed.stderr.strip()}")

# two runs at once into one folder: the second is refused before it touches the first's files
live = os.path.join(out, "live")
proc = subprocess.Popen([pour, "--quiet", "--out", live, *POUR], stderr=subprocess.PIPE, text=True)
for _ in range(300):
    if os.path.exists(os.path.join(live, "run.h5.part")):
        break
    time.sleep(0.05)
check(os.path.exists(os.path.join(live, "run.h5.part")), "the first run is live")
second = run(pour, live, *POUR, "--overwrite")
check(second.returncode == 2 and "in use by another run" in second.stderr,
      f"the second is refused: {second.stderr.strip()}")
check(proc.poll() is None, "the first run was still running when the second was refused")
_, err = proc.communicate(timeout=300)
check(proc.returncode == 0, f"the first run finishes: {err.strip()}")
with h5py.File(os.path.join(live, "run.h5"), "r") as f:
    check(f.attrs["status"] in ("finished", b"finished"), "its run.h5 opens and says finished")
print("output folders: all checks passed")
