#!/usr/bin/env python3
"""Draws a RotatingDrum run: the particles of its last snapshot seen along the drum's axis (x-z),
the drum's wall, the free surface found at the last sample of the last speed (or of the bed at
rest after --stop-and-settle) and the line fitted to its middle part.

Usage: plot_drum.py RUN_FOLDER [--out FILE]   (default FILE: RUN_FOLDER/drum.png)
"""
import argparse
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--out")
    args = parser.parse_args()
    with open(os.path.join(args.run, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    radius = summary["parameters"]["drum-radius"]
    with h5py.File(os.path.join(args.run, "run.h5"), "r") as h5:
        names = sorted(h5["snapshots"].keys())
        snap = h5["snapshots"][names[-1]]
        position, r = snap["position"][()], snap["radius"][()]
        groups = [g for g in h5["drum"].keys() if g != "settled"]
        label = "static" if "static" in groups else max(groups, key=lambda g: int(g.split("_")[1]))
        g = h5["drum"][label]
        sx, sz = g["surface_x"][()], g["surface_z"][()]
        slope, intercept = g.attrs["slope"], g.attrs["intercept"]
        lo, hi = g.attrs["x_fit_lo"], g.attrs["x_fit_hi"]
    mm = 1e3
    fig, ax = plt.subplots(figsize=(5.2, 5.2))
    circles = [Circle((x * mm, z * mm), ri * mm) for (x, _, z), ri in zip(position, r)]
    ax.add_collection(PatchCollection(circles, facecolor="0.6", edgecolor="0.3", linewidth=0.2))
    ax.add_patch(Circle((0, 0), radius * mm, fill=False, color="k", linewidth=1.2))
    ax.plot(sx * mm, sz * mm, ".", color="tab:blue", markersize=3, label="surface (phi = phi_bulk / 2)")
    ax.plot([lo * mm, hi * mm], [(intercept + slope * lo) * mm, (intercept + slope * hi) * mm], "-",
            color="tab:red", linewidth=2, label="fitted line")
    speeds = summary["speeds"]
    if label == "static":
        title = f"at rest after stopping: {summary['static_angle_deg']:.1f} deg"
    else:
        k = int(label.split("_")[1])
        title = (f"{speeds['rpm'][k]:g} rpm (Fr {speeds['froude'][k]:.3g}): "
                 f"{speeds['dynamic_angle_deg'][k]:.1f} +- {speeds['dynamic_angle_std_deg'][k]:.1f} deg")
    p = summary["parameters"]
    ax.set_title(f"RotatingDrum, mu_s {p['mu-s']:g}, mu_r {p['mu-r']:g}, Bo {p['bond-number']:g}\n{title}", fontsize=9)
    ax.set_xlim(-1.05 * radius * mm, 1.05 * radius * mm)
    ax.set_ylim(-1.05 * radius * mm, 1.05 * radius * mm)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.legend(loc="upper right", fontsize=7)
    out = args.out or os.path.join(args.run, "drum.png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
