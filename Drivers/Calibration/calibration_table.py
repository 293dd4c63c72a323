#!/usr/bin/python3
"""The calibration table of docs/calibration.md: the angle of repose (AngleOfRepose) and the
Hausner ratio (ApparentDensity) of the paper's powder for Bo_50 = 0, 4, 15 at two friction levels,
the corners of the paper's Table 2 (mu_s 0.1 / mu_r 0.005, the paper's low pair, and mu_s 0.5 /
mu_r 0.4), each driver on its default scene with --threads 1, at most --jobs runs at a time.
Writes OUT/calibration_table.csv (one row per Bo and friction level) and prints it as a Markdown
table; runs already finished in OUT are reused (delete a run's folder to run it again).
--only runs one of the two drivers (the other's columns are left empty), --friction MUS,MUR
one friction level, and --cup "OPTIONS" gives ApparentDensity a scene of its own (e.g. a smaller
cup and more taps; the run folders then carry a suffix so that they are not mixed up).

usage: calibration_table.py [--build BUILD] [--out OUT] [--jobs N] [--only DRIVER] [--friction MUS,MUR]
                            [--cup "OPTIONS"]"""
import argparse
import csv
import json
import os
import subprocess
import sys
import zlib
from concurrent.futures import ThreadPoolExecutor

BOND_NUMBERS = [0, 4, 15]
FRICTION = [(0.1, 0.005), (0.5, 0.4)]
COLUMNS = ["bond_number", "mu_s", "mu_r", "angle_of_repose_deg", "angle_left_deg", "angle_right_deg",
           "heap_height_d50", "heap_at_rest", "apparent_solid_fraction", "tapped_solid_fraction", "hausner_ratio",
           "bulk_solid_fraction_struck", "bulk_solid_fraction_tapped", "taps", "aor_wall_seconds",
           "density_wall_seconds"]


def run(driver, out, bo, mus, mur, extra):
    summary = os.path.join(out, "summary.json")
    finished = False
    if os.path.exists(summary):
        with open(summary) as f:
            finished = json.load(f).get("finished", False)  # a run stopped by a guard is run again
    if not finished:
        cmd = [driver, "--out", out, "--overwrite", "--quiet", "--threads", "1", "--bond-number", str(bo),
               "--mu-s", str(mus), "--mu-r", str(mur)] + extra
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
    parser.add_argument("--only", choices=["AngleOfRepose", "ApparentDensity"])
    parser.add_argument("--friction", help="one friction level MUS,MUR instead of the two of the table")
    parser.add_argument("--cup", default="", help="extra options of ApparentDensity (its own scene)")
    args = parser.parse_args()
    names = [args.only] if args.only else ["AngleOfRepose", "ApparentDensity"]
    drivers = {name: os.path.join(args.build, "Drivers", "Calibration", name) for name in names}
    extra = {"AngleOfRepose": [], "ApparentDensity": args.cup.split()}
    suffix = {"AngleOfRepose": "", "ApparentDensity": "-cup" + f"{zlib.crc32(args.cup.encode()):08x}" if args.cup else ""}
    friction = [tuple(float(v) for v in args.friction.split(","))] if args.friction else FRICTION
    cases = [(bo, mus, mur) for mus, mur in friction for bo in BOND_NUMBERS]
    jobs = [(name, case) for case in cases for name in drivers]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {(name, case): pool.submit(run, drivers[name], os.path.join(
            args.out, f"{name}-bo{case[0]}-mus{case[1]}-mur{case[2]}{suffix[name]}"), *case, extra[name])
            for name, case in jobs}
        results = {key: f.result() for key, f in futures.items()}
    rows = []
    for case in cases:
        row = {key: "" for key in COLUMNS}
        row.update({"bond_number": case[0], "mu_s": case[1], "mu_r": case[2]})
        a, d = results.get(("AngleOfRepose", case)), results.get(("ApparentDensity", case))
        if a:
            row.update({"angle_of_repose_deg": round(a["angle_of_repose_deg"], 2),
                        "angle_left_deg": round(a["angle_left_deg"], 2), "angle_right_deg": round(a["angle_right_deg"], 2),
                        "heap_height_d50": round(a["heap_height_d50"], 1), "heap_at_rest": a["at_rest"],
                        "aor_wall_seconds": round(a["wall_seconds"])})
        if d:
            row.update({"apparent_solid_fraction": round(d["apparent_solid_fraction"], 4),
                        "tapped_solid_fraction": round(d["tapped_solid_fraction"], 4),
                        "hausner_ratio": round(d["hausner_ratio"], 4), "taps": d["taps_done"],
                        "bulk_solid_fraction_struck": round(d["bulk_solid_fraction_struck"], 4),
                        "bulk_solid_fraction_tapped": round(d["bulk_solid_fraction_tapped"], 4),
                        "density_wall_seconds": round(d["wall_seconds"])})
        rows.append(row)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "calibration_table.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    print("| Bo_50 | mu_s | mu_r | angle of repose (deg) | left / right | height (D50) | apparent phi | tapped phi | "
          "Hausner ratio | bulk phi, struck -> tapped |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    def f(value, digits):
        return "-" if value == "" else f"{value:.{digits}f}"
    for r in rows:
        print(f"| {r['bond_number']} | {r['mu_s']} | {r['mu_r']} | {f(r['angle_of_repose_deg'], 1)} | "
              f"{f(r['angle_left_deg'], 1)} / {f(r['angle_right_deg'], 1)} | {f(r['heap_height_d50'], 1)} | "
              f"{f(r['apparent_solid_fraction'], 3)} | {f(r['tapped_solid_fraction'], 3)} | {f(r['hausner_ratio'], 3)} | "
              f"{f(r['bulk_solid_fraction_struck'], 3)} -> {f(r['bulk_solid_fraction_tapped'], 3)} |")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
