#!/usr/bin/env python3
"""Regenerates the table of docs/rotating-drum.md: the dynamic angle of repose of the paper's powder
in the RotatingDrum scene of that page, for Bo 0, 4, 15 at two friction levels, one run after
another with one thread.

Usage: drum_table.py [--build BUILD] [--out OUT] [--rpm RPM] [--markdown FILE] [--reuse]

Each case writes OUT/bo<Bo>-mus<mu_s>-mur<mu_r>/; --reuse skips a case whose summary.json exists.
Prints the markdown table (and writes it to --markdown if given).
"""
import argparse
import json
import os
import subprocess
import sys

# the start-up is the driver's default, 0.25 revolutions (0.05 was too short to tilt the flat bed)
SCENE = ["--drum-radius", "0.4e-3", "--drum-width", "0.17e-3", "--fill", "0.4",
         "--measure-revolutions", "0.15", "--samples", "8", "--settle-time-max", "0.04"]
FRICTION = [(0.1, 0.01), (0.5, 0.4)]
BOND = [0, 4, 15]


def run_case(build, out, bo, mus, mur, rpm, reuse):
    folder = os.path.join(out, f"bo{bo}-mus{mus}-mur{mur}")
    summary = os.path.join(folder, "summary.json")
    if not (reuse and os.path.exists(summary)):
        command = [os.path.join(build, "Drivers", "Calibration", "RotatingDrum"), *SCENE, "--rpm", str(rpm),
                   "--bond-number", str(bo), "--mu-s", str(mus), "--mu-r", str(mur), "--threads", "1",
                   "--quiet", "--overwrite", "--out", folder]
        subprocess.run(command, check=True)
    with open(summary, encoding="utf-8") as f:
        return json.load(f)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(here, "..", "..", "build"))
    parser.add_argument("--out", default="out/drum-table")
    parser.add_argument("--rpm", type=float, default=150.0)
    parser.add_argument("--markdown")
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()
    rows = ["| Bo | mu_s | mu_r | rpm | Fr | dynamic angle (deg) | std (deg) | samples | bed turns with drum | particles | wall time (s) |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for mus, mur in FRICTION:
        for bo in BOND:
            s = run_case(args.build, args.out, bo, mus, mur, args.rpm, args.reuse)
            k = s["speeds"]
            rows.append(f"| {bo} | {mus} | {mur} | {k['rpm'][0]:g} | {k['froude'][0]:.4f} | "
                        f"{k['dynamic_angle_deg'][0]:.1f} | {k['dynamic_angle_std_deg'][0]:.1f} | "
                        f"{k['samples'][0]:.0f} | {k['bed_rotation'][0]:.2f} | {s['particles_filled']} | "
                        f"{s['wall_seconds']:.0f} |")
            print(rows[-1], flush=True)
    table = "\n".join(rows) + "\n"
    print(table)
    if args.markdown:
        with open(args.markdown, "w", encoding="utf-8") as f:
            f.write(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
