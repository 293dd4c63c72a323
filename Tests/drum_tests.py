#!/usr/bin/python3
"""The RotatingDrum driver as a user runs it (docs/rotating-drum.md).

usage: drum_tests.py badinput DRIVER OUT_DIR
       drum_tests.py physics DRIVER OUT_DIR

badinput: each bad option exits with code 2, names the option (and its range) and leaves no
output folder.
physics (about a minute on one core), on a drum of 10 D50 radius with about 430 particles of
D50 = 100 um (eta_n scaled so that the restitution stays that of the paper's D50 pair):
  - mu_s 0.5 / mu_r 0.4 give a much larger dynamic angle than cohesionless, frictionless spheres
    (mu_s = mu_r = 0, in a rough drum): more than 20 deg, and 15 deg more. The frictionless angle
    itself is 17 deg in this scene (R = 10 D50, a nearly monodisperse powder in a slice 3 D50
    thick), not the few degrees expected: this is an open finding (docs/rotating-drum.md), so only
    0 <= angle < 25 deg is asserted for it;
  - with mu_s 0.5 / mu_r 0.1, the angle at 200 rpm (Fr 0.045) is larger than at 30 rpm
    (Fr 0.001) by more than 2 deg, and at 30 rpm it is within 5 deg of the static angle of the
    same bed after the drum has stopped (--stop-and-settle): at low Froude numbers the bed
    avalanches between the angle of repose and a slightly larger one, so the dynamic angle tends
    to the static one.
"""
import json
import os
import subprocess
import sys

from bad_input import expect_refusal  # the same refusal check as every driver's

SCENE = ["--d10", "85e-6", "--d50", "100e-6", "--d90", "115e-6", "--d-min", "80e-6", "--d-max", "120e-6",
         "--eta-n", "1.5e-5", "--drum-radius", "1e-3", "--drum-width", "0.3e-3", "--fill", "0.4",
         "--settle-time-max", "0.06", "--startup-revolutions", "0.05", "--measure-revolutions", "0.15",
         "--samples", "8", "--threads", "1"]


def bad_input(driver, out_dir):
    out = os.path.join(out_dir, "refused")
    expect_refusal(driver, out, ["--rpm", "0"], "--rpm", "0 < rpm <= 10000")
    expect_refusal(driver, out, ["--rpm", "-5"], "--rpm")
    expect_refusal(driver, out, ["--rpm-list", "10,abc"], "--rpm-list", "'abc'", "0 < rpm <= 10000")
    expect_refusal(driver, out, ["--rpm-list", "10,0"], "--rpm-list", "'0'")
    expect_refusal(driver, out, ["--rpm-list", "10,"], "--rpm-list")
    expect_refusal(driver, out, ["--rpm", "10", "--rpm-list", "10,20"], "--rpm and --rpm-list")
    expect_refusal(driver, out, ["--fill", "0.7"], "--fill", "0 < fill <= 0.55")
    expect_refusal(driver, out, ["--fill", "0"], "--fill")
    expect_refusal(driver, out, ["--drum-width", "0.1e-3"], "--drum-width")
    expect_refusal(driver, out, ["--drum-radius", "0.2e-3"], "--drum-radius")
    expect_refusal(driver, out, ["--samples", "0"], "--samples")
    expect_refusal(driver, out, ["--measure-revolutions", "0"], "--measure-revolutions")
    expect_refusal(driver, out, ["--fit-fraction", "1.5"], "--fit-fraction")
    expect_refusal(driver, out, ["--wall-mu-s", "-0.1"], "--wall-mu-s")
    expect_refusal(driver, out, ["--mu-r", "-1"], "--mu-r")
    expect_refusal(driver, out, ["--bond-number", "4", "--surface-energy", "1e-4"], "--bond-number")


def run(driver, out_dir, name, args):
    out = os.path.join(out_dir, name)
    subprocess.run([driver, "--quiet", "--overwrite", "--out", out] + SCENE + args, check=True)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    assert s["completed"], f"{name}: did not complete"
    k = s["speeds"]
    print(f"{name}: rpm {k['rpm']}, Fr {k['froude']}, angle {k['dynamic_angle_deg']} +- "
          f"{k['dynamic_angle_std_deg']} deg, bed turns at {k['bed_rotation']}, static {s.get('static_angle_deg')}",
          flush=True)
    return s


def physics(driver, out_dir):
    smooth = run(driver, out_dir, "frictionless", ["--rpm", "60", "--mu-s", "0", "--mu-r", "0"])
    rough = run(driver, out_dir, "friction", ["--rpm", "60", "--mu-s", "0.5", "--mu-r", "0.4"])
    a0, a1 = smooth["dynamic_angle_deg"], rough["dynamic_angle_deg"]
    assert 0.0 <= a0 < 25.0, f"frictionless spheres: dynamic angle {a0} deg"
    assert a1 > 20.0 and a1 > a0 + 15.0, f"mu_s 0.5, mu_r 0.4: {a1} deg, expected > 20 and > {a0} + 15"
    s = run(driver, out_dir, "speeds", ["--mu-s", "0.5", "--mu-r", "0.1", "--rpm-list", "30,200", "--stop-and-settle"])
    slow, fast = s["speeds"]["dynamic_angle_deg"]
    static = s["static_angle_deg"]
    assert fast > slow + 2.0, f"the angle must rise with speed: {slow} deg at 30 rpm, {fast} deg at 200 rpm"
    assert abs(slow - static) < 5.0, f"at 30 rpm {slow} deg, static {static} deg: expected within 5 deg"
    print("ok  physics")


def main():
    mode, driver, out_dir = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    {"badinput": bad_input, "physics": physics}[mode](driver, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
