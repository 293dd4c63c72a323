#!/usr/bin/python3
"""Analysis/plot.py on a tiny blade run: the four figures per run, and the study figures over four
runs (the tiny run and three copies with other mu_s, mu_r, MF and cv); PNG files > 1 kB; the
master curve fitted by FitMasterCurve and, without it, by numpy, with the same result.
usage: plot_test.py BLADE_SPREADING PLOT_PY FIT_MASTER_CURVE SCRATCH_DIR [driver options...]"""
import json
import os
import re
import shutil
import subprocess
import sys

PER_RUN = ["phi_bar.png", "top_view.png", "side_view.png", "retained_psd.png"]
STUDY = ["mf_map.png", "cv_mf.png"]
failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def png_ok(path):
    if not os.path.isfile(path):
        return False
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 1024


def plot(script, *args):
    done = subprocess.run([script, *args], capture_output=True, text=True)
    print(done.stdout + done.stderr)
    return done.returncode, done.stdout + done.stderr


def fitted(text):
    m = re.search(r"p2 = ([0-9.eE+-]+), d2 = ([0-9.eE+-]+)", text)
    return (float(m.group(1)), float(m.group(2))) if m else None


def main():
    driver, script, fit_binary, scratch = sys.argv[1:5]
    shutil.rmtree(scratch, ignore_errors=True)
    run = os.path.join(scratch, "run")
    subprocess.run([driver, "--quiet", "--out", run, *sys.argv[5:]], check=True)
    summary = json.load(open(os.path.join(run, "summary.json")))
    check(all(k in summary for k in ("cv", "phi_bar_mean", "phi_bar_std")), "summary.json has cv, phi_bar_mean, phi_bar_std")
    check(0.0 < summary["phi_bar_mean"] < 0.64 and summary["cv"] > 0.0,
          f"phi_bar mean {summary['phi_bar_mean']:.3f}, cv {summary['cv']:.3f}")
    xdmf = os.path.join(run, "run.xdmf")
    check(os.path.isfile(xdmf) and "phi_bar" in open(xdmf).read() and "/snapshots/000000" in open(xdmf).read(),
          "run.xdmf beside run.h5, with the snapshots and the phi_bar map")

    # Three more runs: copies with other friction, MF and cv (on the paper's curve p2 = 3, d2 = 20.5).
    runs = [run]
    for name, mu_s, mu_r, mf in [("b", 0.5, 0.005, 0.10), ("c", 0.1, 0.5, 0.30), ("d", 0.5, 0.5, 0.05)]:
        copy = os.path.join(scratch, name)
        shutil.copytree(run, copy)
        s = dict(summary, mass_fraction=mf, cv=1.0 / ((100 * mf / 20) ** 0.5 + (100 * mf / 20.5) ** 3))
        s["parameters"] = dict(summary["parameters"], **{"mu-s": mu_s, "mu-r": mu_r})
        json.dump(s, open(os.path.join(copy, "summary.json"), "w"))
        runs.append(copy)

    code, text = plot(script, *runs, "--out", os.path.join(scratch, "study"), "--fit-binary", fit_binary)
    check(code == 0, f"plot.py on four runs exits 0 (got {code})")
    for r in runs:
        for png in PER_RUN:
            check(png_ok(os.path.join(r, png)), f"{os.path.basename(r)}/{png} is a PNG > 1 kB")
    for png in STUDY:
        check(png_ok(os.path.join(scratch, "study", png)), f"study/{png} is a PNG > 1 kB")
    check("fitted by FitMasterCurve" in text, "the master curve was fitted by the FitMasterCurve binary")
    by_binary = fitted(text)

    code, text = plot(script, *runs, "--out", os.path.join(scratch, "numpy"), "--fit-binary", "none")
    check(code == 0 and "fitted with numpy" in text, "without the binary the curve is fitted with numpy")
    check(png_ok(os.path.join(scratch, "numpy", "cv_mf.png")), "numpy/cv_mf.png is a PNG > 1 kB")
    by_numpy = fitted(text)
    check(by_binary is not None and by_numpy is not None and
          all(abs(a / b - 1) < 1e-4 for a, b in zip(by_binary, by_numpy)),
          f"numpy and FitMasterCurve agree: {by_numpy} vs {by_binary}")

    code, text = plot(script, run, runs[1], "--out", os.path.join(scratch, "two"))
    check(code == 0 and "mf_map.png skipped" in text, "two (mu_s, mu_r) points: the contour map is skipped with a message")
    code, text = plot(script, os.path.join(scratch, "no_such_run"))
    check(code == 2 and "no_such_run" in text, "a missing run folder: exit 2 naming it")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
