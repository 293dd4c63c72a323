#!/usr/bin/python3
"""The dissipated energy split by cause adds up and goes where the physics says: a frictionless
impact dissipates only through the normal dashpot, a sphere launched sliding only through sliding
friction (apart from its resting normal dashpot), a sphere rolling to rest against rolling friction
through rolling friction.

usage: dissipation_channels.py BIN_DIR OUT_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys


def run(binary, out, args):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([binary, "--quiet", "--out", out] + args, check=True, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["energy"]


def check(name, ok, text):
    print(("ok   " if ok else "FAIL ") + name + ": " + text)
    return ok


def main():
    bin_dir, out = sys.argv[1:3]
    tests = os.path.join(bin_dir, "SelfTests")
    good = True
    e = run(os.path.join(tests, "ParticleWallImpact"), os.path.join(out, "impact"), ["--speed", "0.1"])
    parts = e["dissipated_normal"] + e["dissipated_sliding"] + e["dissipated_rolling"]
    good &= check("frictionless impact", e["dissipated"] > 0 and e["dissipated_normal"] == e["dissipated"]
                  and e["dissipated_sliding"] == 0 and e["dissipated_rolling"] == 0,
                  f"normal {e['dissipated_normal']:.4e} of {e['dissipated']:.4e} J, sliding {e['dissipated_sliding']}, "
                  f"rolling {e['dissipated_rolling']}")
    good &= check("channels add up", math.isclose(parts, e["dissipated"], rel_tol=1e-12), f"{parts:.6e} J")

    # launched sliding at v0 without spin: rolls at 5/7 v0; sliding friction takes 2/7 of the energy
    radius, density, v0 = 18.5e-6, 4430.0, 0.01
    mass = density * 4.0 / 3.0 * math.pi * radius ** 3
    lost = 0.5 * mass * v0 ** 2 * (1.0 - (5.0 / 7.0) ** 2 * 1.4)  # 1.4: rotational energy of rolling
    e = run(os.path.join(tests, "SphereOnPlane"), os.path.join(out, "sliding"),
            ["--speed", str(v0), "--mu-s", "0.3", "--time-max", "0.005"])
    good &= check("sliding to rolling", abs(e["dissipated_sliding"] / lost - 1) < 2e-3 and e["dissipated_rolling"] == 0
                  and e["dissipated_normal"] < 1e-3 * lost,
                  f"sliding {e['dissipated_sliding']:.5e} J vs the 2/7 of the kinetic energy {lost:.5e} J, "
                  f"normal {e['dissipated_normal']:.2e}, rolling {e['dissipated_rolling']}")

    # rolling without slip until rest against rolling friction: all of 7/10 m v0^2 goes to rolling
    kinetic = 0.7 * mass * v0 ** 2
    e = run(os.path.join(tests, "SphereOnPlane"), os.path.join(out, "rolling"),
            ["--speed", str(v0), "--spin", str(v0 / radius), "--mu-s", "0.5", "--mu-r", "0.05"])
    good &= check("rolling to rest", abs(e["dissipated_rolling"] / kinetic - 1) < 2e-3
                  and abs(e["dissipated_sliding"]) < 2e-3 * kinetic,
                  f"rolling {e['dissipated_rolling']:.5e} J vs 7/10 m v0^2 = {kinetic:.5e} J, "
                  f"sliding {e['dissipated_sliding']:.2e}, normal {e['dissipated_normal']:.2e}")
    return 0 if good else 1


if __name__ == "__main__":
    sys.exit(main())
