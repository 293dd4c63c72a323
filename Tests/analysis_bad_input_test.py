#!/usr/bin/python3
"""Analysis/plot.py and FitMasterCurve on corrupt, truncated or repeated inputs: a message naming
the problem and (for bad input) exit code 2, never a traceback or a crash. The runs are synthetic
(a small run.h5 written with h5py beside a summary.json), so the test takes seconds.
plot.py: a truncated run.h5, one of random bytes; a summary.json that is not JSON, truncated, not
UTF-8, nested too deep or a JSON list; summaries lacking keys or with text for numbers (left out of
the study figures with a message). FitMasterCurve: the same summaries, a run given twice (also as
its folder and its file), --p1 <= 0 and non-finite --p1 or --d1.
usage: analysis_bad_input_test.py FIT_MASTER_CURVE PLOT_PY SCRATCH_DIR"""
import json
import os
import random
import shutil
import subprocess
import sys

import h5py
import numpy as np

failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def run(command):
    done = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=120)
    return done.returncode, done.stdout + done.stderr


def write_run(folder, summary):
    """A run folder: run.h5 (parameters, a 2000-point dataset, no snapshots) and summary.json
    (a dict is written as JSON, bytes or str as they are, None: no summary.json)."""
    os.makedirs(folder, exist_ok=True)
    with h5py.File(os.path.join(folder, "run.h5"), "w") as f:
        f.create_group("parameters").attrs["mu-s"] = 0.1
        f.create_dataset("energy/time", data=np.linspace(0.0, 1.0, 2000))
    if summary is not None:
        data = summary if isinstance(summary, (bytes, str)) else json.dumps(summary)
        with open(os.path.join(folder, "summary.json"), "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
    return folder


def spreading_summary(mf, mu_s, mu_r):
    cv = 1.0 / ((100 * mf / 20.0) ** 0.5 + (100 * mf / 20.5) ** 3.0)
    return {"tool": "blade", "mass_fraction": mf, "cv": cv, "parameters": {"mu-s": mu_s, "mu-r": mu_r}}


def main():
    fit, plot, scratch = sys.argv[1:4]
    plot = [sys.executable, plot]
    shutil.rmtree(scratch, ignore_errors=True)
    good = [write_run(os.path.join(scratch, f"good{i}"), spreading_summary(0.05 + 0.08 * i, 0.1 * (i + 1), 0.05 * i))
            for i in range(5)]
    code, text = run(plot + good[:3] + ["--out", os.path.join(scratch, "study"), "--fit-binary", fit])
    check(code == 0 and "Traceback" not in text, f"plot.py on three good synthetic runs: exit 0 (got {code})")

    # --- plot.py: unreadable run.h5 or summary.json: exit 2, a message naming the file -------------
    truncated = write_run(os.path.join(scratch, "truncated_h5"), spreading_summary(0.2, 0.1, 0.1))
    h5 = os.path.join(truncated, "run.h5")
    with open(h5, "r+b") as f:
        f.truncate(os.path.getsize(h5) // 2)
    noise = write_run(os.path.join(scratch, "noise_h5"), spreading_summary(0.2, 0.1, 0.1))
    with open(os.path.join(noise, "run.h5"), "wb") as f:
        f.write(bytes(random.Random(1).randrange(256) for _ in range(4096)))
    bad_summaries = {"not_json": "{ not json", "truncated_json": json.dumps(spreading_summary(0.2, 0.1, 0.1))[:30],
                     "not_utf8": b"{\"mass_fraction\": \xff\xfe}", "deep_json": "[" * 100000 + "]" * 100000,
                     "json_list": "[0.2, 0.5]", "json_number": "0.2"}
    for name, text_ in bad_summaries.items():
        write_run(os.path.join(scratch, name), text_)
    for name, words in [("truncated_h5", ["truncated_h5/run.h5"]), ("noise_h5", ["noise_h5/run.h5"]),
                        ("not_json", ["not_json/summary.json"]), ("truncated_json", ["truncated_json/summary.json"]),
                        ("not_utf8", ["not_utf8/summary.json"]), ("deep_json", ["deep_json/summary.json"]),
                        ("json_list", ["json_list/summary.json", "JSON list"]),
                        ("json_number", ["json_number/summary.json"])]:
        code, text = run(plot + [good[0], os.path.join(scratch, name), "--out", os.path.join(scratch, "s_" + name)])
        check(code == 2 and "Traceback" not in text and "plot.py: error:" in text and all(w in text for w in words),
              f"plot.py, {name}: exit 2 with a message naming {words[0]} (got {code}: {text.strip()[-300:]})")

    # --- plot.py: summaries lacking keys or with text for numbers: left out of the study figures ----
    lacking = {"no_parameters": {"mass_fraction": 0.2, "cv": 0.4},
               "text_mu_s": dict(spreading_summary(0.2, 0.1, 0.1), parameters={"mu-s": "abc", "mu-r": 0.1}),
               "text_mf": dict(spreading_summary(0.2, 0.1, 0.1), mass_fraction="abc"),
               "list_parameters": dict(spreading_summary(0.2, 0.1, 0.1), parameters=[0.1, 0.2]),
               "huge_mu_r": dict(spreading_summary(0.2, 0.1, 0.1), parameters={"mu-s": 0.1, "mu-r": 10 ** 400}),
               "list_tool": dict(spreading_summary(0.2, 0.1, 0.1), tool=["blade"]),
               "text_cv": dict(spreading_summary(0.2, 0.1, 0.1), cv="abc", size_class_edges="x")}
    for name, summary in lacking.items():
        folder = write_run(os.path.join(scratch, name), None)
        with open(os.path.join(folder, "summary.json"), "w") as f:
            f.write(json.dumps(summary).replace('"mu-r": ' + str(10 ** 400), '"mu-r": 1' + "0" * 400))
        code, text = run(plot + good[:2] + [folder, "--out", os.path.join(scratch, "s_" + name), "--fit-binary", fit])
        check(code in (0, 1) and "Traceback" not in text and ("left out" in text or name in ("list_tool", "text_cv")),
              f"plot.py, {name}: no traceback, the run left out of the study figures (got {code}: "
              f"{text.strip()[-300:]})")
    identical = [write_run(os.path.join(scratch, f"same{i}"), spreading_summary(0.2, 0.1 * (i + 1), 0.1))
                 for i in range(3)]
    code, text = run(plot + identical + ["--out", os.path.join(scratch, "s_same"), "--fit-binary", "none"])
    check(code == 0 and "Traceback" not in text and "no fit" in text,
          f"plot.py, three runs with one MF and cv: 'no fit' (numpy), no traceback (got {code}: {text.strip()[-200:]})")

    # --- FitMasterCurve: corrupt summaries, a run given twice, p1 <= 0 --------------------------------
    def refused(args, *words, what):
        code, text = run([fit] + args)
        check(code == 2 and "FitMasterCurve: error:" in text and all(w in text for w in words),
              f"FitMasterCurve, {what}: exit 2 with a message naming {words} (got {code}: {text.strip()[-300:]})")

    code, text = run([fit, "--quiet"] + good)
    check(code == 0, f"FitMasterCurve on five good runs: exit 0 (got {code}: {text.strip()})")
    for name in bad_summaries:
        refused([os.path.join(scratch, name)] + good, os.path.join(name, "summary.json"), what=name)
    for name, value in (("text", '"abc"'), ("object", '{"a": 1}'), ("overflow", "1e999"), ("percent", "45"),
                        ("negative", "-0.1")):
        folder = write_run(os.path.join(scratch, "mf_" + name), '{"mass_fraction": %s, "cv": 0.5}' % value)
        refused([folder] + good, folder, "mass_fraction", what=f"mass_fraction {value}")
    refused([write_run(os.path.join(scratch, "no_mf"), {"cv": 0.5})] + good, "no mass_fraction",
            what="no mass_fraction")
    refused(good + [good[1]], f"run '{good[1]}' is given twice", what="a run given twice")
    refused(good + [os.path.join(good[2], "summary.json")], "given twice", f"also as '{good[2]}'",
            what="a run given as its folder and its summary.json")
    refused(good + [os.path.join(scratch, ".", os.path.basename(good[0]), "")], "given twice",
            what="a run given as another path to the same folder")
    for option, value in (("--p1", "0"), ("--p1", "-0.5"), ("--p1", "nan"), ("--p1", "inf"), ("--d1", "inf"),
                          ("--d1", "0")):
        refused([option, value] + good, f"option {option}", "out of range", what=f"{option} {value}")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
