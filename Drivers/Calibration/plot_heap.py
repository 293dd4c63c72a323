#!/usr/bin/python3
"""Draws an AngleOfRepose run's heap: the particles of the last snapshot seen from the side (x, z;
all y), the surface profile, the points of each flank that were fitted and the fitted lines, with
the angles in the legend.

usage: plot_heap.py RUN_DIR [--output PNG]   (default RUN_DIR/heap_profile.png)"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--output")
    args = parser.parse_args()
    path = os.path.join(args.run, "run.h5")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.exit(f"plot_heap.py: cannot read {path}: {e}")
    with f:
        if "heap" not in f:
            sys.exit(f"plot_heap.py: {path} has no /heap (not an AngleOfRepose run, or it was stopped)")
        heap = f["heap"]
        x, z = heap["profile_x"][...], heap["profile_height"][...]
        lines = {side: heap[f"fit_{side}/line"][...] for side in ("left", "right")}
        attrs = dict(heap.attrs)
        snaps = f["snapshots"]
        last = snaps[sorted(snaps.keys())[-1]]
        pos, rad = last["position"][...], last["radius"][...]
    um = 1e6
    height, peak = attrs["height"], attrs["peak_x"]
    lo, hi = attrs["fit_low"] * height, attrs["fit_high"] * height
    fig, ax = plt.subplots(figsize=(9, 4.2))
    ax.add_collection(PatchCollection([Circle((p[0] * um, p[2] * um), r * um) for p, r in zip(pos, rad)],
                                      facecolor="0.8", edgecolor="0.6", linewidth=0.3))
    ax.plot(x * um, z * um, color="k", linewidth=0.8, label="surface profile (topmost particle surface)")
    for side, colour in (("left", "tab:blue"), ("right", "tab:red")):
        slope, intercept = lines[side]
        mask = (z >= lo) & (z <= hi) & ((x < peak) if side == "left" else (x > peak))
        angle = np.degrees(np.arctan(abs(slope)))
        ax.plot(x[mask] * um, z[mask] * um, "o", color=colour, markersize=3)
        xs = np.linspace(x.min(), x.max(), 200)
        zs = slope * xs + intercept
        keep = (zs >= 0) & ((xs <= peak) if side == "left" else (xs >= peak))
        ax.plot(xs[keep] * um, zs[keep] * um, "--", color=colour, label=f"{side} flank fit: {angle:.1f} deg")
    ax.axhspan(lo * um, hi * um, color="0.9", zorder=-1, label=f"fitted band {attrs['fit_low']:.1f}-{attrs['fit_high']:.1f} H")
    ax.set_xlabel("x (um)")
    ax.set_ylabel("z (um)")
    ax.set_aspect("equal")
    ax.set_xlim(x.min() * um - 20, x.max() * um + 20)
    ax.set_ylim(0, max(z.max(), height) * um * 1.35)
    ax.set_title(f"angle of repose {attrs['angle_of_repose_deg']:.1f} deg, heap height {height * um:.0f} um")
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    output = args.output or os.path.join(args.run, "heap_profile.png")
    fig.savefig(output, dpi=130)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
