#!/usr/bin/python3
"""Study/validation_report.py on synthetic results: a study that obeys every statement T1-T6 gets
'holds' for each; one that breaks a statement gets 'does not hold' for it, one with a map
incomplete 'not run'; figures are written;
the full-scene study's fixed options come from its study.json; a missing results.csv, or a scene
value in neither results.csv nor study.json, exits 2.  validation_report_test.py SOURCE_DIR WORK_DIR"""
import csv
import json
import os
import subprocess
import sys

import numpy as np

source, work = sys.argv[1], sys.argv[2]
script = os.path.join(source, "Study", "validation_report.py")
sys.path.insert(0, os.path.join(source, "Analysis"))
from plot import master_curve  # noqa: E402

MU_S, MU_R = (0.05, 0.2, 0.5), (0.005, 0.1, 0.4)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def mf_model(tool, bo, v, s, r, broken):
    slide = (s - 0.05) / 0.45
    if bo == 15:
        mf = 20.0 - 10.0 * r / 0.4 + 6.0 * slide
        if tool == "roller" and s == 0.05 and r == 0.4:
            mf += 60.0 * (v - 0.01)  # a higher speed raises it
    else:
        mf = 45.0 - 27.0 * slide - 3.0 * slide * r / 0.4 - (0.3 if bo == 4 else 0.0)
        mf += 40.0 * (0.1 - v)  # falls with speed
    if tool == "roller":
        mf += -8.0 if broken == "T2" else 8.0
    return mf


def write_study(folder, broken=None):
    cases = []
    for tool, bos in (("blade", (0, 4, 15)), ("roller", (0, 15))):
        for bo in bos:
            for s in MU_S:
                for r in MU_R:
                    cases.append((tool, bo, 0.1, s, r, 1))
                    if s != 0.2 and r != 0.1 and not (tool == "roller" and bo == 15):
                        cases.append((tool, bo, 0.1, s, r, 2))
    cases += [("blade", 0, v, 0.05, 0.005, 1) for v in (0.01, 0.05)]
    cases += [("roller", 15, v, 0.05, 0.4, 1) for v in (0.01, 0.05)]
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(7)
    with open(os.path.join(folder, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["index", "case", "status", "tool", "driver", "bond-number", "tool-speed", "mu-s", "mu-r", "seed",
                    "mass_fraction", "cv", "cv_xy"])
        for i, (tool, bo, v, s, r, seed) in enumerate(cases):
            mf = mf_model(tool, bo, v, s, r, broken) + (0.4 if seed == 2 else -0.4)
            d2 = 20.5 if tool == "blade" else 23.5
            cv = master_curve(mf, 3.0, d2) * np.exp(0.03 * rng.standard_normal())
            w.writerow([i, f"case{i}", "finished", tool, "D", bo, v, s, r, seed, mf / 100.0, cv, 0.9 * cv])
        w.writerow([len(cases), "failed", "failed", "blade", "D", 0, 0.1, 0.05, 0.005, 3, "", "", ""])


def write_full_study(folder, fixed):
    """The full-scene study as Study writes it: its fixed options are only in study.json."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "study.json"), "w") as f:
        json.dump({"name": "full", "fixed": fixed}, f)
    with open(os.path.join(folder, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["index", "case", "status", "tool", "driver", "tool-speed", "mass_fraction", "cv", "cv_xy"])
        for i, (tool, v, mf) in enumerate((("blade", 0.1, 11.0), ("blade", 0.01, 45.0), ("roller", 0.1, 21.0),
                                           ("roller", 0.01, 55.0))):
            w.writerow([i, f"{tool}{v}", "finished", tool, "D", v, mf / 100.0, 0.5, 0.45])


def run(folder, *extra):
    return subprocess.run(["/usr/bin/python3", script, folder, *extra], capture_output=True, text=True)


good = os.path.join(work, "good")
write_study(good)
done = run(good)
check(done.returncode == 0, f"the report runs (exit {done.returncode}: {done.stderr.strip()[-300:]})")
verdicts = json.load(open(os.path.join(good, "verdicts.json")))
for name, result in verdicts["statements"].items():
    check(result["verdict"] == "holds", f"{name} holds on the obeying study: {result['verdict']} ({result['numbers']})")
check(abs(verdicts["seed_spread_pp"] - 0.8 / np.sqrt(2)) < 1e-9, f"seed spread {verdicts['seed_spread_pp']:.4f} pp")
for name in ("mf_maps.png", "cv_mf.png", "speed.png", "verdicts.md"):
    path = os.path.join(good, name)
    check(os.path.isfile(path) and os.path.getsize(path) > 1000, f"{name} written")

with open(os.path.join(good, "verdicts.md")) as f:
    md = f.read()
titles = [f"{tool}, Bo {bo}, 100 mm/s" for tool, bo in (("blade", 0), ("blade", 4), ("blade", 15), ("roller", 0), ("roller", 15))]
check(all(t in md for t in titles) and md.count("\n| 0.05 | ") == 5 and md.count("\n| 0.5 | ") == 5,
      "verdicts.md has the five MF maps as tables, a row per mu_s")
corner = mf_model("blade", 0.0, 0.1, 0.05, 0.005, None)
check(f"| 0.05 | {corner - 0.4:.2f} / {corner + 0.4:.2f} (" in md, f"a map cell gives each seed's MF ({corner:.2f} +- 0.4)")

broken = os.path.join(work, "broken")
write_study(broken, broken="T2")
done = run(broken)
result = json.load(open(os.path.join(broken, "verdicts.json")))["statements"]["T2"]
check(done.returncode == 0 and result["verdict"] == "does not hold", f"a blade above the roller breaks T2: {result['verdict']}")

partial = os.path.join(work, "partial")  # the blade's Bo 15 map without its mu_s 0.5 row, the roller's line without 10 mm/s
os.makedirs(partial, exist_ok=True)
with open(os.path.join(good, "results.csv")) as f, open(os.path.join(partial, "results.csv"), "w") as g:
    g.writelines(line for line in f if not (",blade,D,15," in line and ",0.5," in line)
                 and ",roller,D,15,0.01," not in line)
done = run(partial)
result = json.load(open(os.path.join(partial, "verdicts.json")))["statements"]
check(done.returncode == 0 and result["T2"]["verdict"] == result["T3"]["verdict"] == result["T4"]["verdict"] == "not run",
      f"an incomplete Bo 15 map gives no T2, T3 or T4 verdict: {result['T3']['verdict']}, {result['T3']['numbers']}")
check(result["T5"]["verdict"] == "not run" and "roller 2 of the 3" in result["T5"]["numbers"],
      f"a speed line without its slowest point gives no T5 verdict: {result['T5']['verdict']}, {result['T5']['numbers']}")

full = os.path.join(work, "full")
write_full_study(full, {"preset": "paper", "mu-s": "0.05", "mu-r": "0.005", "bond-number": "0", "threads": "2"})
done = run(good, "--full", full)
statements = json.load(open(os.path.join(good, "verdicts.json")))["statements"]
check(done.returncode == 0 and "full scene blade 45.0 % at 10 mm/s" in statements["T5"]["numbers"],
      f"the full scene's speed line is read with study.json's fixed options: {statements['T5']['numbers'][-120:]}")
check(abs(statements["T2"]["mf_max"]["roller"] - 55.0) < 1e-9, f"the full scene's MF_max counts: {statements['T2']['mf_max']}")

write_full_study(full, {"preset": "paper", "mu-s": "0.05", "bond-number": "0"})
done = run(good, "--full", full)
check(done.returncode == 2 and "mu-r" in done.stderr and "study.json" in done.stderr,
      f"a scene value nowhere: exit {done.returncode}, {done.stderr.strip()}")

done = run(os.path.join(work, "missing"))
check(done.returncode == 2 and "results.csv" in done.stderr, f"no results.csv: exit {done.returncode}, {done.stderr.strip()}")
sys.exit(1 if failures else 0)
