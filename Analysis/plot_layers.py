#!/usr/bin/python3
"""Figures of a MultiLayerSpreading run (Debian's python3 with h5py, numpy and matplotlib).

usage: Analysis/plot_layers.py RUN_FOLDER [--out DIR]
writes into DIR (default: the run folder)
  layers_phi_bar.png     one row per layer: phi_bar over that layer's slab z in [(k-1) gap, k gap]
                         (left) and over the whole bed up to its top, z in [0, k gap] (right), each
                         as it was when that layer had come to rest, with MF, cv and solid fraction
  layers_side_view.png   the bed at the end seen from the side (x-z), each particle coloured by the
                         layer whose dose brought it, with the layers' tops drawn
Exit codes: 0 done, 2 bad input (not a multi-layer run)."""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_common import save  # noqa: E402


def layer_groups(h5):
    if "layers" not in h5:
        raise SystemExit(2)
    names = [n for n in h5["layers"] if n.startswith("layer_")]
    return sorted(names, key=lambda n: int(n.split("_")[1]))


def draw_map(ax, group, title, vmax):
    phi = group["phi_bar"][()]
    x, y = group["x"][()] * 1e3, group["y"][()] * 1e3
    dx, dy = (x[1] - x[0]) if len(x) > 1 else 1.0, (y[1] - y[0]) if len(y) > 1 else 1.0
    extent = (x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2)
    image = ax.imshow(phi, origin="lower", extent=extent, vmin=0.0, vmax=vmax, cmap="viridis", aspect="equal")
    ax.set_title(title, fontsize=8)
    ax.set_ylabel("y (mm)", fontsize=8)
    ax.tick_params(labelsize=7)
    return image


def plot_maps(h5, names, path):
    vmax = max(float(np.max(h5["layers"][n]["bed"]["phi_bar"][()])) for n in names)
    vmax = max(vmax, max(float(np.max(h5["layers"][n]["phi_bar"][()])) for n in names), 1e-3)
    fig, axes = plt.subplots(len(names), 2, figsize=(10.0, 0.6 + 1.9 * len(names)), squeeze=False,
                             constrained_layout=True)
    for row, name in enumerate(names):
        g = h5["layers"][name]
        a = g.attrs
        k = int(a["layer"])
        slab = (f"layer {k}, z in [{a['z_bottom'] * 1e6:.0f}, {a['z_top'] * 1e6:.0f}] um\n"
                f"MF {100 * a['mass_fraction']:.1f} % (slab {100 * a['slab_mass_fraction']:.1f} %), "
                f"cv {a['cv']:.2f}, solid fraction {a['solid_fraction']:.3f}")
        bed = (f"bed after layer {k}, z < {a['z_top'] * 1e6:.0f} um\n"
               f"MF {100 * a['bed_mass_fraction']:.1f} %, cv {a['bed_cv']:.2f}, "
               f"solid fraction {a['bed_solid_fraction']:.3f}")
        image = draw_map(axes[row][0], g, slab, vmax)
        draw_map(axes[row][1], g["bed"], bed, vmax)
    for ax in axes[-1]:
        ax.set_xlabel("x (mm)", fontsize=8)
    fig.colorbar(image, ax=axes, shrink=0.8, label="phi_bar")
    save(fig, path)


def plot_side(h5, names, path):
    snaps = sorted(h5["snapshots"])
    last = h5["snapshots"][snaps[-1]]
    x, z, r, ids = (last["position"][:, 0], last["position"][:, 2], last["radius"][()], last["id"][()])
    dosed = np.array([h5["layers"][n].attrs["dosed_particles"] for n in names])
    first_id = np.concatenate([[0], np.cumsum(dosed)])  # ids are given in order of insertion
    origin = np.searchsorted(first_id, ids, side="right")  # 1 for the first dose, ...
    fig, ax = plt.subplots(figsize=(9.0, 3.0))
    colours = plt.get_cmap("tab10")
    for k in range(1, len(names) + 1):
        keep = origin == k
        ax.scatter(x[keep] * 1e3, z[keep] * 1e3, s=(r[keep] * 1e6 / 6.0) ** 2, color=colours(k - 1),
                   label=f"dose {k}", linewidths=0)
    for n in names:
        a = h5["layers"][n].attrs
        ax.axhline(a["z_top"] * 1e3, color="grey", lw=0.6, ls="--")
    a = h5["layers"][names[0]].attrs
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_ylim(0.0, max(float(np.max(z + r)), a["z_top"] * len(names)) * 1e3 * 1.15)
    ax.set_title(f"the bed at t = {last.attrs['time']:.3f} s (dashed: the layers' tops; heights from the platform)",
                 fontsize=9)
    ax.legend(fontsize=7, loc="upper right", markerscale=2)
    save(fig, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    out = args.out or args.run
    try:
        h5 = h5py.File(os.path.join(args.run, "run.h5"), "r")
    except OSError as e:
        print(f"{args.run}: cannot open run.h5: {e}")
        return 2
    with h5:
        if "layers" not in h5:
            print(f"{args.run}: not a multi-layer run (no /layers in run.h5)")
            return 2
        names = layer_groups(h5)
        os.makedirs(out, exist_ok=True)
        plot_maps(h5, names, os.path.join(out, "layers_phi_bar.png"))
        plot_side(h5, names, os.path.join(out, "layers_side_view.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
