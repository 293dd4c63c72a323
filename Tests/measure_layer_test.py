#!/usr/bin/python3
"""MeasureLayer on a tiny blade run: with the run's own coarse-graining settings it gives the
run's summary.json values bit for bit (the same particles, the same code); a narrower kernel gives
a larger cv and keeps the mass-conserving mean; bad input exits 2 with a message naming the option
and prints nothing on stdout.
usage: measure_layer_test.py BLADE_SPREADING MEASURE_LAYER SCRATCH_DIR [driver options...]"""
import json
import os
import shutil
import subprocess
import sys

import h5py

blade, measure, scratch, scene = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
failures = []
KEYS = ["cv", "phi_bar_mean", "phi_bar_std", "cv_xy", "phi_bar_xy_mean", "phi_bar_xy_std", "cg_width",
        "cg_cutoff", "cg_grid", "mass_fraction"]


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def measured(*args):
    done = subprocess.run([measure, *args], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
run = os.path.join(scratch, "run")
subprocess.run([blade, "--out", run, "--quiet", *scene], check=True)
with open(os.path.join(run, "summary.json")) as f:
    summary = json.load(f)

code, out, err = measured("--run", run)
check(code == 0, f"MeasureLayer --run RUN exits 0 ({code}; {err.strip()})")
again = json.loads(out) if code == 0 else {}
same = {k: (again.get(k), summary.get(k)) for k in KEYS if again.get(k) != summary.get(k)}
check(not same, f"the run's own settings give summary.json's values exactly (differing: {same})")
code, out_file, _ = measured("--run", os.path.join(run, "run.h5"))
check(code == 0 and json.loads(out_file)["cv"] == summary["cv"], "RUN may name run.h5 itself")

code, out, err = measured("--run", run, "--cg-width", str(summary["cg_width"] / 2))
narrow = json.loads(out) if code == 0 else {}
check(code == 0 and narrow["cg_width"] == summary["cg_width"] / 2, f"--cg-width is applied ({narrow.get('cg_width')})")
check(code == 0 and narrow["cv"] > 1.2 * summary["cv"] and narrow["cv_xy"] > 1.2 * summary["cv_xy"],
      f"half the kernel width raises cv and cv_xy ({narrow.get('cv')} against {summary['cv']}, "
      f"{narrow.get('cv_xy')} against {summary['cv_xy']})")
check(code == 0 and abs(narrow["phi_bar_xy_mean"] / summary["phi_bar_xy_mean"] - 1) < 0.1,
      f"the mass-conserving mean hardly moves ({narrow.get('phi_bar_xy_mean')} against "
      f"{summary['phi_bar_xy_mean']}: only the kernel's spill at the region's ends changes)")
code, out, err = measured("--run", run, "--cg-grid", "50")
check(code == 0 and json.loads(out)["cg_grid"] == 50, "--cg-grid is applied")

unfinished = os.path.join(scratch, "unfinished.h5")
shutil.copy(os.path.join(run, "run.h5"), unfinished)
with h5py.File(unfinished, "r+") as h5:
    del h5["layer"]
bad = [(["--run", run, "--cg-width", "0"], "--cg-width"),
       (["--run", run, "--cg-grid", "0"], "--cg-grid"),
       (["--run", os.path.join(scratch, "missing")], "--run"),
       (["--run", unfinished], "not a finished spreading run"),
       (["--run", os.path.join(run, "summary.json")], "HDF5"),
       ([], "--run is required"),
       (["--run", run, "--cg-wdth", "1e-5"], "cg-wdth")]
for args, named in bad:
    code, out, err = measured(*args)
    check(code == 2 and named in err and not out and "Traceback" not in err,
          f"{' '.join(args) or '(no options)'}: exit 2 naming '{named}', stdout empty ({code}: {err.strip()})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
