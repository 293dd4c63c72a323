#!/usr/bin/python3
"""The Hausner ratio of ApparentDensity runs from the level after every tap (docs/calibration.md,
"The Hausner ratio with drop taps"), as a Markdown table: one row per run folder.

The driver's hausner_ratio uses the level after the last tap alone. The level moves from one tap
to the next as grains near the surface settle, so this script also gives the ratio of the mean
level over the last K taps (--last, 5 by default) and the standard deviation of the ratio over
those taps (the tap-to-tap scatter). The mean is an estimate of the tapped state only once the
level has stopped falling: the slope column is the level's drift per tap over those K taps (a
least-squares line); a drift comparable to the scatter means the powder was still compacting.
"mass kept" is the mass in the cup after the taps over the struck mass (below 1: grains were
thrown out of the cup).

Reads RUN/summary.json and RUN/run.h5 (/density/surface_height_after_tap: the level after every
tap but the last; the last is the summary's tapped_surface_height).

usage: hausner_levels.py [--last K] RUN [RUN ...]"""
import argparse
import json
import os
import sys

import h5py
import numpy as np


def load(run):
    """The summary and the level after each tap (every tap, the last included) of a run folder."""
    summary_path, h5_path = os.path.join(run, "summary.json"), os.path.join(run, "run.h5")
    for path in (summary_path, h5_path):
        if not os.path.isfile(path):
            raise ValueError(f"{run}: no {os.path.basename(path)} (not an ApparentDensity run folder?)")
    with open(summary_path) as f:
        s = json.load(f)
    if s.get("driver") != "ApparentDensity":
        raise ValueError(f"{run}: summary.json is of driver {s.get('driver')!r}, not ApparentDensity")
    if not s.get("phases_completed") or s.get("taps_done", 0) < 1:
        raise ValueError(f"{run}: the run did not finish its taps (phases_completed false or no tap)")
    with h5py.File(h5_path, "r") as h5:
        if "density/surface_height_after_tap" not in h5:
            raise ValueError(f"{run}: run.h5 has no /density/surface_height_after_tap")
        levels = np.asarray(h5["density/surface_height_after_tap"][()], dtype=float)
    return s, np.append(levels, s["tapped_surface_height"])


def ratio_of_level(s, level):
    """The Hausner ratio if the level after the taps were `level`: mass over L W (H - drop)."""
    cup_height = s["parameters"]["cup-height"]
    area = s["cup_volume"] / cup_height
    tapped_volume = area * (cup_height - (s["struck_surface_height"] - level))
    return s["tapped_mass"] / tapped_volume / s["apparent_density"]


def row(run, last):
    s, levels = load(run)
    if len(levels) < last:
        raise ValueError(f"{run}: {len(levels)} taps, fewer than --last {last}")
    tail = levels[-last:]
    ratios = np.array([ratio_of_level(s, h) for h in tail])
    drift = np.polyfit(np.arange(last), tail, 1)[0] if last > 1 else 0.0
    p = s["parameters"]
    return {
        "bo": p["bond-number"], "seed": p["seed"], "taps": s["taps_done"],
        "apparent": s["apparent_solid_fraction"], "tapped": s["tapped_solid_fraction"],
        "hausner": s["hausner_ratio"], "hausner_mean": ratio_of_level(s, tail.mean()),
        "scatter": ratios.std(ddof=1) if last > 1 else 0.0, "drop_um": (s["struck_surface_height"] - levels[-1]) * 1e6,
        "drift_um": drift * 1e6, "bulk_struck": s["bulk_solid_fraction_struck"],
        "bulk_tapped": s["bulk_solid_fraction_tapped"], "particles": s["struck_particles"],
        "kept": s["tapped_mass"] / s["struck_mass"], "not_at_rest": s["taps_not_at_rest"],
        "wall": s["wall_seconds"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--last", type=int, default=5, help="taps whose levels are averaged (at least 1)")
    parser.add_argument("runs", nargs="+", help="ApparentDensity output folders")
    args = parser.parse_args()
    if args.last < 1:
        sys.exit(f"hausner_levels.py: option --last: must be at least 1, got {args.last}")
    try:
        rows = [row(run, args.last) for run in args.runs]
    except (ValueError, KeyError, OSError) as e:
        sys.exit(f"hausner_levels.py: {e}")
    k = args.last
    print(f"| Bo_50 | seed | taps | apparent phi | tapped phi | Hausner ratio (last tap) | Hausner ratio (mean level, last {k}) "
          f"| scatter (sd over last {k}) | level's drop (um) | drift (um/tap, last {k}) | bulk phi, struck -> tapped "
          "| particles | mass kept | taps not at rest | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['bo']:g} | {r['seed']} | {r['taps']} | {r['apparent']:.3f} | {r['tapped']:.3f} | {r['hausner']:.3f} | "
              f"{r['hausner_mean']:.3f} | {r['scatter']:.3f} | {r['drop_um']:.1f} | {r['drift_um']:+.1f} | "
              f"{r['bulk_struck']:.3f} -> {r['bulk_tapped']:.3f} | {r['particles']} | {r['kept']:.3f} | "
              f"{r['not_at_rest']} | {r['wall']:.0f} |")


if __name__ == "__main__":
    main()
