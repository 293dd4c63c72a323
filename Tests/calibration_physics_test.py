#!/usr/bin/python3
"""A physics check of the AngleOfRepose driver that can fail: on a small heap (0.8 mm plate, a
0.17 mm slice, 0.025 mm^3 poured; about 600 particles), frictionless, cohesionless spheres
(--mu-s 0 --mu-r 0) give a heap of a few degrees, while mu_s = 0.5, mu_r = 0.4 give a much steeper
one. Asserts angle(frictionless) < 10 deg, angle(frictional) > 20 deg, and a difference of more
than 12 deg; both flanks must be fitted, and the frictional heap must be taller than 5 D50.

usage: calibration_physics_test.py ANGLE_OF_REPOSE_DRIVER OUT_DIR"""
import json
import os
import shutil
import subprocess
import sys

SCENE = ["--base-width", "0.8e-3", "--width", "0.17e-3", "--powder-volume", "0.025e-9", "--pour-rate", "2e-9",
         "--pour-height", "0.7e-3", "--pour-width", "0.15e-3", "--settle-time-max", "0.1",
         "--rest-energy-ratio", "1e-3", "--snapshot-interval", "0.1", "--restart-interval", "0", "--threads", "1"]


def angle(driver, out, friction):
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([driver, "--quiet", "--out", out] + SCENE + friction, capture_output=True, text=True)
    assert proc.returncode == 0, f"{friction}: exit {proc.returncode}: {proc.stderr.strip()}"
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    print(f"{' '.join(friction)}: angle {s['angle_of_repose_deg']:.2f} deg (left {s['angle_left_deg']:.2f}, right "
          f"{s['angle_right_deg']:.2f}), height {s['heap_height_d50']:.2f} D50, {s['particles_in_heap']} particles, "
          f"at rest: {s['at_rest']}")
    assert s["fit_valid"], f"{friction}: a flank was not fitted"
    return s


def main():
    driver, out = sys.argv[1], sys.argv[2]
    smooth = angle(driver, os.path.join(out, "frictionless"), ["--mu-s", "0", "--mu-r", "0"])
    rough = angle(driver, os.path.join(out, "frictional"), ["--mu-s", "0.5", "--mu-r", "0.4"])
    a, b = smooth["angle_of_repose_deg"], rough["angle_of_repose_deg"]
    assert a < 10.0, f"frictionless spheres: {a:.2f} deg, expected a few degrees (< 10)"
    assert b > 20.0, f"mu_s 0.5, mu_r 0.4: {b:.2f} deg, expected > 20"
    assert b - a > 12.0, f"friction raises the angle by only {b - a:.2f} deg"
    assert rough["heap_height_d50"] > 5.0, f"frictional heap only {rough['heap_height_d50']:.2f} D50 tall"
    print("calibration physics: OK")


if __name__ == "__main__":
    main()
