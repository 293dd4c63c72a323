#!/usr/bin/python3
"""Drivers/Benchmarks/RestitutionAccuracy.py on a short sweep (about 10 s): e = 0.2 at t_c/20 and
t_c/50, 4 starts per setting. summary.json's structure, every value finite, and what must hold
physically: with either dashpot velocity the finer step has the smaller mean error, and the
predicted dashpots' mean error is several times smaller than the half-step dashpots' at the same
step (measured at t_c/50: -3.6e-4 against -8.0e-3 over these 4 starts). Bad input exits 2 naming the
option.
usage: restitution_accuracy_test.py RESTITUTION_ACCURACY_PY BUILD_DIR SCRATCH_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def run(script, *args):
    done = subprocess.run([script, *args], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def main():
    script, build, scratch = sys.argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    out = os.path.join(scratch, "sweep")
    for args, option in [(["--ratios", "0.3"], "--ratios"), (["--ratios", "0.02,0.05"], "--ratios"),
                         (["--phases", "0"], "--phases"), (["--restitutions", "1.5"], "--restitutions"),
                         (["--build", os.path.join(scratch, "no-build")], "--build")]:
        code, _, err = run(script, "--build", build, *args)
        check(code == 2 and option in err, f"{' '.join(args)}: exit 2 naming {option} (got {code}: {err.strip()[-120:]})")

    code, text, err = run(script, "--build", build, "--out", out, "--ratios", "0.05,0.02", "--restitutions", "0.2",
                          "--phases", "4", "--quiet")
    check(code == 0, f"the sweep runs (exit {code}: {err.strip()[-200:]})")
    if code != 0:
        return 1
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = summary["rows"]
    check(summary["driver"] == "RestitutionAccuracy" and len(rows) == 8, f"8 rows ({len(rows)})")
    check(os.path.isfile(os.path.join(out, "table.md")) and os.path.isfile(os.path.join(out, "table.txt")), "tables written")
    check(not os.path.exists(os.path.join(out, "runs")), "the runs are removed without --keep-runs")
    keys = ["restitution_default_start", "error_mean", "error_median", "error_min", "error_max"]
    check(all(math.isfinite(r[k]) for r in rows for k in keys) and all(len(r["errors"]) == 4 for r in rows),
          "every value finite, 4 starts per row")
    mean = {(r["geometry"], r["dashpot_velocity"], r["ratio"]): r["error_mean"] for r in rows}
    for geometry in ("pair", "wall"):
        for scheme in ("half-step", "predicted"):
            coarse, fine = mean[(geometry, scheme, 0.05)], mean[(geometry, scheme, 0.02)]
            check(abs(fine) < abs(coarse), f"{geometry} {scheme}: the finer step's mean error is smaller "
                  f"({fine:.2e} against {coarse:.2e})")
        half, predicted = mean[(geometry, "half-step", 0.02)], mean[(geometry, "predicted", 0.02)]
        check(abs(predicted) < abs(half) / 3, f"{geometry} t_c/50: predicted {predicted:.2e}, half-step {half:.2e}")
    print(open(os.path.join(out, "table.txt")).read())
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
