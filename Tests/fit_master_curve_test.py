#!/usr/bin/python3
"""FitMasterCurve end to end: synthetic runs' summary.json files (blade d2 = 20.5, roller d2 = 23.5,
p2 = 3, noise 0.03 in cv) are fitted within 3 sigma and 10 %, per tool with --group-by; bad input
gives exit code 2 with a message naming the problem.
usage: fit_master_curve_test.py FIT_MASTER_CURVE SCRATCH_DIR"""
import json
import os
import random
import shutil
import subprocess
import sys


def curve(mf, p2, d2):
    return 1.0 / ((mf / 20.0) ** 0.5 + (mf / d2) ** p2)


def write_run(folder, tool, mf, cv):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump({"tool": tool, "mass_fraction": mf / 100.0, "cv": cv, "parameters": {"tool-speed": 0.01}}, f)


def run(binary, *args):
    done = subprocess.run([binary, *args], capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def main():
    binary, scratch = sys.argv[1], sys.argv[2]
    shutil.rmtree(scratch, ignore_errors=True)
    rng = random.Random(5)
    truth = {"blade": 20.5, "roller": 23.5}
    runs = []
    for tool, d2 in truth.items():
        for i in range(30):
            mf = 2.0 + 43.0 * (i + 0.5) / 30
            folder = os.path.join(scratch, f"{tool}{i:02d}")
            write_run(folder, tool, mf, max(curve(mf, 3.0, d2) + rng.gauss(0.0, 0.03), 1e-3))
            runs.append(folder)
    write_run(os.path.join(scratch, "empty"), "blade", 0.0, None)  # an empty layer: cv null, skipped
    runs.append(os.path.join(scratch, "empty"))
    failures = []

    def check(condition, text):
        print(("ok   " if condition else "FAIL ") + text)
        if not condition:
            failures.append(text)

    out = os.path.join(scratch, "fit.json")
    code, text = run(binary, "--out", out, "--group-by", "tool", *runs)
    check(code == 0, f"--group-by tool exits 0 (got {code}: {text.strip()})")
    fit = json.load(open(out))
    for tool, d2 in truth.items():
        g = fit["groups"][tool]
        check(g["n"] == 30 and g["converged"], f"{tool}: 30 points, converged")
        check(abs(g["p2"] - 3.0) < 3 * g["p2_sigma"] and abs(g["p2"] / 3.0 - 1) < 0.1,
              f"{tool}: p2 = {g['p2']:.3f} +- {g['p2_sigma']:.3f} recovers 3")
        check(abs(g["d2"] - d2) < 3 * g["d2_sigma"] and abs(g["d2"] / d2 - 1) < 0.1,
              f"{tool}: d2 = {g['d2']:.3f} +- {g['d2_sigma']:.3f} recovers {d2}")
        check(0.02 < g["residual_rms"] < 0.04, f"{tool}: residual rms {g['residual_rms']:.4f} is the noise 0.03")
    check(fit["skipped"] == 1, "the empty layer (cv null) is skipped")

    code, text = run(binary, "--out", out, *[r for r in runs if "blade" in r])  # run folders, one group
    fit = json.load(open(out))
    check(code == 0 and fit["n"] == 30 and abs(fit["d2"] / 20.5 - 1) < 0.1, f"one group: d2 = {fit['d2']:.3f}")

    code, text = run(binary, *runs[:2])
    check(code == 2 and "too few points" in text, f"two runs: exit 2, 'too few points' ({text.strip()})")
    code, text = run(binary, os.path.join(scratch, "nothing_here.json"), *runs[:5])
    check(code == 2 and "nothing_here.json" in text, f"unreadable file: exit 2 naming it ({text.strip()})")
    bad = os.path.join(scratch, "bad.json")
    open(bad, "w").write("{ not json")
    code, text = run(binary, bad, *runs[:5])
    check(code == 2 and "bad.json" in text, f"malformed JSON: exit 2 ({text.strip()})")
    code, text = run(binary, "--group-by", "no_such_key", *runs[:5])
    check(code == 2 and "no_such_key" in text, f"missing group key: exit 2 ({text.strip()})")
    code, text = run(binary, "--no-such-option", *runs[:5])
    check(code == 2, f"unknown option: exit 2 ({text.strip()})")
    code, text = run(binary, "--help")
    check(code == 0 and "--group-by" in text, "--help: exit 0, lists the options")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
