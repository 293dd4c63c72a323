#!/usr/bin/python3
"""Drivers/Calibration/hausner_levels.py on a synthetic ApparentDensity run folder whose ratios are
known by hand: a 1 x 1 x 10 cup (cup volume 10), struck level 9, apparent density 1, mass 10;
levels after five taps 9, 8, 8.5, 7.5, 8 (the last is the summary's tapped_surface_height).
With --last 3 the mean level is 8, the tapped volume 10 - (9 - 8) = 9 and the ratio 10/9; the
last tap's ratio is also 10/9; the three taps' ratios 10/9.5, 10/8.5, 10/9 give the scatter; the
drift of levels 8.5, 7.5, 8 is -0.25 per tap. Then bad input: no run.h5, too few taps, --last 0.

usage: hausner_levels_test.py SCRIPT WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np


def make_run(folder, levels):
    os.makedirs(folder, exist_ok=True)
    summary = {"driver": "ApparentDensity", "phases_completed": True, "taps_done": len(levels),
               "parameters": {"cup-height": 10.0, "bond-number": 4, "seed": 3},
               "cup_volume": 10.0, "struck_surface_height": 9.0, "tapped_surface_height": levels[-1],
               "tapped_mass": 10.0, "struck_mass": 10.0, "apparent_density": 1.0,
               "apparent_solid_fraction": 0.5, "tapped_solid_fraction": 0.5 * 10 / 9, "hausner_ratio": 10 / 9,
               "bulk_solid_fraction_struck": 0.6, "bulk_solid_fraction_tapped": 0.61, "struck_particles": 100,
               "taps_not_at_rest": 0, "wall_seconds": 1.0}
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(summary, f)
    with h5py.File(os.path.join(folder, "run.h5"), "w") as h5:
        h5.create_dataset("density/surface_height_after_tap", data=np.array(levels[:-1]))


def run(script, *args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def main():
    script, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    good = os.path.join(work, "good")
    make_run(good, [9.0, 8.0, 8.5, 7.5, 8.0])
    p = run(script, "--last", "3", good)
    assert p.returncode == 0, p.stderr
    row = [c.strip() for c in p.stdout.strip().splitlines()[-1].strip("|").split("|")]
    ratios = np.array([10 / 9.5, 10 / 8.5, 10 / 9])
    expected = {0: "4", 1: "3", 2: "5", 5: f"{10 / 9:.3f}", 6: f"{10 / 9:.3f}", 7: f"{ratios.std(ddof=1):.3f}",
                8: f"{1e6:.1f}", 9: f"{-0.25e6:+.1f}", 12: "1.000"}
    for column, value in expected.items():
        assert row[column] == value, f"column {column}: {row[column]} != {value} in {row}"
    # bad input: a message naming the problem, non-zero exit, no traceback
    missing = os.path.join(work, "missing")
    make_run(missing, [9.0, 8.0])
    os.remove(os.path.join(missing, "run.h5"))
    for args, words in [([missing], "no run.h5"), (["--last", "6", good], "fewer than --last 6"),
                        (["--last", "0", good], "--last")]:
        p = run(script, *args)
        assert p.returncode != 0 and words in p.stderr and "Traceback" not in p.stderr, (args, p.stderr)
    print("hausner_levels.py: ratios, scatter and drift as by hand; bad input refused")


if __name__ == "__main__":
    main()
