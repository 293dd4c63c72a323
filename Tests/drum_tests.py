#!/usr/bin/python3
"""The RotatingDrum driver as a user runs it (docs/rotating-drum.md).

usage: drum_tests.py badinput DRIVER OUT_DIR
       drum_tests.py friction DRIVER OUT_DIR
       drum_tests.py speeds DRIVER OUT_DIR

badinput: each bad option exits with code 2, names the option (and its range) and leaves no
output folder.
friction (in the suite, about 1 CPU minute): a drum of R = 10 D50 with about 390 particles of
D50 = 100 um (eta_n scaled so that the restitution stays that of the paper's D50 pair) at 15 rpm
(Fr 2.5e-4, the slow end of the rolling regime): mu_s 0.5 / mu_r 0.4 give a dynamic angle of more
than 30 deg and 20 deg more than cohesionless, frictionless spheres; these give less than 16 deg
(measured 13 deg: not the few degrees of a poured heap, see the findings in docs/rotating-drum.md)
and, after the drum has stopped, a bed at rest within 3 deg of their dynamic angle. Both beds turn
with the drum at more than 0.3 of its speed (on average over the bed: the rough wall carries them;
a wall without rolling friction leaves frictionless spheres spinning in place, the bed unturned).
speeds (by hand, about 2.5 CPU minutes: too long for the suite): a drum of R = 20 D50 (about
1530 particles), mu_s 0.5 / mu_r 0.1: the angle at 200 rpm (Fr 0.09) is more than 2 deg above the
one at 10 rpm (Fr 2.2e-4). At 10 rpm the bed slumps: it avalanches at least once, the angle it
comes to rest at after its avalanches is within 3 deg of the static angle of the same bed after
the drum has stopped, and the time mean lies between that rest angle and the avalanche angle (the
time mean itself is about 6 deg above the static angle in a drum this small, see
docs/rotating-drum.md). The fast speed runs first (its start-up from the flat settled bed is short
in time), then the slow one, whose bed comes from a steeper angle and avalanches down to its own.
"""
import json
import os
import subprocess
import sys

from bad_input import expect_refusal  # the same refusal check as every driver's

POWDER = ["--d10", "85e-6", "--d50", "100e-6", "--d90", "115e-6", "--d-min", "80e-6", "--d-max", "120e-6",
          "--eta-n", "1.5e-5", "--drum-width", "0.3e-3", "--fill", "0.4", "--settle-time-max", "0.06",
          "--threads", "1"]
SLOW = POWDER + ["--drum-radius", "1e-3", "--rpm", "15", "--measure-revolutions", "0.12", "--samples", "10"]
SPEEDS = POWDER + ["--drum-radius", "2e-3", "--rpm-list", "200,10", "--startup-revolutions", "0.03",
                   "--startup-time-min", "0.15", "--measure-revolutions", "0.1", "--measure-time-min", "0.15",
                   "--samples", "48", "--stop-and-settle"]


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
    expect_refusal(driver, out, ["--avalanche-drop", "0"], "--avalanche-drop", "0 < avalanche-drop <= 90")
    expect_refusal(driver, out, ["--startup-time-min", "-1"], "--startup-time-min", "0 <= startup-time-min <= 100")
    expect_refusal(driver, out, ["--measure-time-min", "-1"], "--measure-time-min")
    expect_refusal(driver, out, ["--wall-mu-s", "-0.1"], "--wall-mu-s")
    expect_refusal(driver, out, ["--mu-r", "-1"], "--mu-r")
    expect_refusal(driver, out, ["--bond-number", "4", "--surface-energy", "1e-4"], "--bond-number")


def run(driver, out_dir, name, args):
    out = os.path.join(out_dir, name)
    subprocess.run([driver, "--quiet", "--overwrite", "--out", out] + args, check=True)
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    assert s["completed"], f"{name}: did not complete"
    k = s["speeds"]
    print(f"{name}: rpm {k['rpm']}, Fr {k['froude']}, angle {k['dynamic_angle_deg']} +- "
          f"{k['dynamic_angle_std_deg']} deg, bed turns at {k['bed_rotation']}, avalanches {k['avalanches']} from "
          f"{k['avalanche_angle_deg']} deg to {k['rest_angle_deg']} deg, static {s.get('static_angle_deg')}",
          flush=True)
    return s


def friction(driver, out_dir):
    # the frictionless bed turns by its small angle in 0.08 rev; the rough one needs 0.2 rev to pass 45 deg
    smooth = run(driver, out_dir, "frictionless", SLOW + ["--mu-s", "0", "--mu-r", "0", "--startup-revolutions", "0.08",
                                                          "--stop-and-settle"])
    rough = run(driver, out_dir, "friction", SLOW + ["--mu-s", "0.5", "--mu-r", "0.4", "--startup-revolutions", "0.2"])
    a0, a1, rest = smooth["dynamic_angle_deg"], rough["dynamic_angle_deg"], smooth["static_angle_deg"]
    for name, s in (("frictionless", smooth), ("friction", rough)):
        carried = s["speeds"]["bed_rotation"][0]
        assert carried > 0.3, f"{name}: the bed turns at {carried} of the drum: the rough wall must carry it"
    assert 0.0 <= a0 < 16.0, f"frictionless spheres: dynamic angle {a0} deg, expected < 16"
    assert abs(a0 - rest) < 3.0, f"frictionless spheres: dynamic {a0} deg, at rest {rest} deg: expected within 3 deg"
    assert a1 > 30.0 and a1 > a0 + 20.0, f"mu_s 0.5, mu_r 0.4: {a1} deg, expected > 30 and > {a0} + 20"
    print("ok  friction")


def speeds(driver, out_dir):
    s = run(driver, out_dir, "speeds", SPEEDS + ["--mu-s", "0.5", "--mu-r", "0.1"])
    k = s["speeds"]
    fast, slow = k["dynamic_angle_deg"]
    static, slumps = s["static_angle_deg"], k["avalanches"][1]
    rest, top = k["rest_angle_deg"][1], k["avalanche_angle_deg"][1]
    assert fast > slow + 2.0, f"the angle must rise with speed: {slow} deg at 10 rpm, {fast} deg at 200 rpm"
    assert slumps >= 1 and rest is not None, f"at 10 rpm the bed must slump: {slumps} avalanches, rest angle {rest}"
    assert abs(rest - static) < 3.0, f"at 10 rpm the bed rests at {rest} deg after avalanches, static {static} deg: " \
                                     "expected within 3 deg"
    assert rest < slow < top, f"at 10 rpm the mean {slow} deg must lie between the rest {rest} and avalanche {top} deg"
    print("ok  speeds")


def main():
    mode, driver, out_dir = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    {"badinput": bad_input, "friction": friction, "speeds": speeds}[mode](driver, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
