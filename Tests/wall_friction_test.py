#!/usr/bin/python3
"""The powder's friction against the tool and the substrate (--tool-mu-s, --tool-mu-r,
--substrate-mu-s, --substrate-mu-r) in short blade runs on the tiny scene (settling cut to 0.01 s).

same-or-different: the four options given explicitly with the powder's values give a run
  bit-identical to one without them (summary.json, every dataset of run.h5, the recorded
  parameters); --tool-mu-s 0.5 against the powder's 0.1 gives another run (summary, final state).
frictionless-powder: with --mu-s 0 --mu-r 0 the run dissipates nothing by friction; sliding
  friction on the tool alone, or sliding and rolling friction on the substrate alone, switch the
  friction laws on: the run dissipates by sliding (and rolling), and ends in another state.

usage: wall_friction_test.py BLADE_DRIVER OUT_DIR CASE"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = ["--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume", "0.016e-9", "--heap-x-min", "0.2e-3",
         "--heap-x-max", "0.6e-3", "--layer-x-min", "0.6e-3", "--layer-x-max", "1.5e-3", "--tool-speed", "0.1",
         "--settle-time-max", "0.01", "--relax-time-max", "0.002", "--snapshot-interval", "0.01",
         "--restart-interval", "0", "--threads", "1"]
WALL_OPTIONS = ["tool-mu-s", "tool-mu-r", "substrate-mu-s", "substrate-mu-r"]


def run(driver, out, args):
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([driver, "--quiet", "--out", out] + SCENE + args, capture_output=True, text=True)
    assert proc.returncode == 0, f"{args}: exit {proc.returncode}: {proc.stderr.strip()}"
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        parameters = dict(f["parameters"].attrs)
    for name in WALL_OPTIONS:  # recorded where --mu-s is, with the value the run used
        assert summary["parameters"][name] == parameters[name], (name, summary["parameters"][name], parameters[name])
    e = summary["energy"]
    print(f"{' '.join(args)}: MF {summary['mass_fraction']:.4f}, {summary['particles_retained']} retained, "
          f"dissipated {e['dissipated']:.4e} J (sliding {e['dissipated_sliding']:.3e}, rolling "
          f"{e['dissipated_rolling']:.3e})")
    return summary


def identical_summaries(a, b):
    """compare_summary.py with no tolerance (timings and the output folder aside)."""
    proc = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "compare_summary.py"), "--rtol", "0", "--atol", "0",
                           os.path.join(a, "summary.json"), os.path.join(b, "summary.json")],
                          capture_output=True, text=True)
    return proc.returncode == 0, proc.stdout.strip().splitlines()[-1]


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def final_positions(path):
    with h5py.File(path, "r") as f:
        last = sorted(f["snapshots"])[-1]
        return f["snapshots"][last]["position"][()], f["snapshots"][last]["id"][()]


def same_or_different(driver, out_dir):
    powder = ["--mu-s", "0.1", "--mu-r", "0.005"]
    default, explicit, tool = (os.path.join(out_dir, n) for n in ("default", "explicit", "tool"))
    s = run(driver, default, powder)
    assert [s["parameters"][n] for n in WALL_OPTIONS] == [0.1, 0.005, 0.1, 0.005], s["parameters"]
    run(driver, explicit, powder + ["--tool-mu-s", "0.1", "--tool-mu-r", "0.005", "--substrate-mu-s", "0.1",
                                    "--substrate-mu-r", "0.005"])
    same, line = identical_summaries(default, explicit)
    assert same, f"explicit values equal to the powder's changed the summary: {line}"
    a, b = datasets(os.path.join(default, "run.h5")), datasets(os.path.join(explicit, "run.h5"))
    differ = [k for k in a if k not in b or not np.array_equal(a[k], b[k])]
    assert a.keys() == b.keys() and not differ, f"run.h5 differs in {differ[:5]}"
    print(f"explicit = default: summary bit-identical ({line}), all {len(a)} datasets of run.h5 equal")
    t = run(driver, tool, powder + ["--tool-mu-s", "0.5"])
    assert t["parameters"]["tool-mu-s"] == 0.5 and t["parameters"]["substrate-mu-s"] == 0.1, t["parameters"]
    same, line = identical_summaries(default, tool)
    assert not same, "--tool-mu-s 0.5 gave the same summary as the powder's 0.1"
    (xa, ida), (xt, idt) = final_positions(os.path.join(default, "run.h5")), final_positions(os.path.join(tool, "run.h5"))
    assert not (np.array_equal(ida, idt) and np.array_equal(xa, xt)), "the same final state"
    print(f"--tool-mu-s 0.5 differs: {line}; MF {s['mass_fraction']:.4f} -> {t['mass_fraction']:.4f}")


def frictionless_powder(driver, out_dir):
    powder = ["--mu-s", "0", "--mu-r", "0"]
    cases = {"none": [], "tool": ["--tool-mu-s", "0.3"], "substrate": ["--substrate-mu-s", "0.3", "--substrate-mu-r", "0.05"]}
    s = {name: run(driver, os.path.join(out_dir, name), powder + args) for name, args in cases.items()}
    e = {name: summary["energy"] for name, summary in s.items()}
    assert e["none"]["dissipated_sliding"] == 0 and e["none"]["dissipated_rolling"] == 0, e["none"]
    # sliding friction on the tool only: the sliding law is on (a few % of the dissipation), rolling is not
    assert e["tool"]["dissipated_sliding"] > 1e-3 * e["tool"]["dissipated"], e["tool"]
    assert e["tool"]["dissipated_rolling"] == 0, e["tool"]
    assert e["substrate"]["dissipated_sliding"] > 1e-3 * e["substrate"]["dissipated"], e["substrate"]
    assert e["substrate"]["dissipated_rolling"] > 1e-3 * e["substrate"]["dissipated"], e["substrate"]
    for name in ("tool", "substrate"):
        same, line = identical_summaries(os.path.join(out_dir, "none"), os.path.join(out_dir, name))
        assert not same, f"friction on the {name} alone gave the frictionless run"
    print("friction on a wall alone switches the friction law on: sliding (and rolling) dissipation where the "
          "frictionless powder has none")


def main():
    driver, out_dir, case = sys.argv[1:4]
    cases = {"same-or-different": same_or_different, "frictionless-powder": frictionless_powder}
    if case not in cases:
        sys.exit(f"unknown case {case!r}; cases: {', '.join(cases)}")
    out = os.path.join(out_dir, case)
    os.makedirs(out, exist_ok=True)
    cases[case](driver, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
