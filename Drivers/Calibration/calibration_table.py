#!/usr/bin/python3
"""The calibration table of docs/calibration.md: the angle of repose (AngleOfRepose) and the
Hausner ratio (ApparentDensity) of the paper's powder for Bo_50 = 0, 4, 15 at two friction levels,
the corners of the paper's Table 2 (mu_s 0.1 / mu_r 0.005, the paper's low pair, and mu_s 0.5 /
mu_r 0.4), each driver on its default scene with --threads 1, at most --jobs runs at a time.
Writes OUT/calibration_table.csv (one row per Bo and friction level) and prints it as a Markdown
table; runs already finished in OUT are reused (delete a run's folder to run it again).

usage: calibration_table.py [--build BUILD] [--out OUT] [--jobs N]"""
import argparse
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

BOND_NUMBERS = [0, 4, 15]
FRICTION = [(0.1, 0.005), (0.5, 0.4)]
COLUMNS = ["bond_number", "mu_s", "mu_r", "angle_of_repose_deg", "angle_left_deg", "angle_right_deg",
           "heap_height_d50", "heap_at_rest", "apparent_solid_fraction", "tapped_solid_fraction", "hausner_ratio",
           "bulk_solid_fraction_struck", "bulk_solid_fraction_tapped", "taps", "aor_wall_seconds",
           "density_wall_seconds"]


def run(driver, out, bo, mus, mur):
    summary = os.path.join(out, "summary.json")
    if not os.path.exists(summary):
        cmd = [driver, "--out", out, "--overwrite", "--quiet", "--threads", "1", "--bond-number", str(bo),
               "--mu-s", str(mus), "--mu-r", str(mur)]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            sys.exit(f"{' '.join(cmd)}: exit {proc.returncode}: {proc.stderr.strip()}")
    with open(summary) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--build", default=os.path.join(here, "..", "..", "build"))
    parser.add_argument("--out", default="out/calibration-table")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    drivers = {name: os.path.join(args.build, "Drivers", "Calibration", name)
               for name in ("AngleOfRepose", "ApparentDensity")}
    cases = [(bo, mus, mur) for mus, mur in FRICTION for bo in BOND_NUMBERS]
    jobs = [(name, case) for case in cases for name in drivers]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {(name, case): pool.submit(run, drivers[name], os.path.join(
            args.out, f"{name}-bo{case[0]}-mus{case[1]}-mur{case[2]}"), *case) for name, case in jobs}
        results = {key: f.result() for key, f in futures.items()}
    rows = []
    for case in cases:
        a, d = results[("AngleOfRepose", case)], results[("ApparentDensity", case)]
        rows.append({"bond_number": case[0], "mu_s": case[1], "mu_r": case[2],
                     "angle_of_repose_deg": round(a["angle_of_repose_deg"], 2),
                     "angle_left_deg": round(a["angle_left_deg"], 2), "angle_right_deg": round(a["angle_right_deg"], 2),
                     "heap_height_d50": round(a["heap_height_d50"], 1), "heap_at_rest": a["at_rest"],
                     "apparent_solid_fraction": round(d["apparent_solid_fraction"], 4),
                     "tapped_solid_fraction": round(d["tapped_solid_fraction"], 4),
                     "hausner_ratio": round(d["hausner_ratio"], 4), "taps": d["taps_done"],
                     "bulk_solid_fraction_struck": round(d["bulk_solid_fraction_struck"], 4),
                     "bulk_solid_fraction_tapped": round(d["bulk_solid_fraction_tapped"], 4),
                     "aor_wall_seconds": round(a["wall_seconds"]), "density_wall_seconds": round(d["wall_seconds"])})
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "calibration_table.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    print("| Bo_50 | mu_s | mu_r | angle of repose (deg) | left / right | height (D50) | apparent phi | tapped phi | "
          "Hausner ratio | bulk phi, struck -> tapped |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['bond_number']} | {r['mu_s']} | {r['mu_r']} | {r['angle_of_repose_deg']:.1f} | "
              f"{r['angle_left_deg']:.1f} / {r['angle_right_deg']:.1f} | {r['heap_height_d50']:.1f} | "
              f"{r['apparent_solid_fraction']:.3f} | {r['tapped_solid_fraction']:.3f} | {r['hausner_ratio']:.3f} | "
              f"{r['bulk_solid_fraction_struck']:.3f} -> {r['bulk_solid_fraction_tapped']:.3f} |")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
