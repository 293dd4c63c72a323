#!/usr/bin/python3
"""Figures of DPM runs (Debian's python3 with h5py, numpy and matplotlib).

Per run folder (run.h5, and summary.json when the run wrote one) it writes into that folder:
  phi_bar.png       the depth-averaged volume fraction map over the layer (true aspect ratio, the
                    colour scale on the data's range) with its histogram (spreading runs)
  top_view.png      the last snapshot seen from above (x-y), particles coloured by diameter; for a
                    spreading run the plate with the layer region
  side_view.png     a snapshot seen from the side (x-z), particles coloured by speed; for a spreading
                    run the heap in front of the tool (snapshot nearest the middle of spreading),
                    with the tool drawn there and where it stopped; for any other run the last one
  retained_psd.png  the fraction and the number of particles of each size class retained on the
                    plate / in the layer (spreading runs)
A figure a run cannot have is skipped with a one-line message ("no phi_bar.png: ...").
Given several runs, it also writes into --out DIR:
  mf_map.png        MF over (mu_s, mu_r), a contour map of the scattered runs
  cv_mf.png         cv against MF with the fitted master curve and the cv_u = 0.2, cv_m = 0.9 lines
The master curve is fitted by the FitMasterCurve binary when it is found (--fit-binary,
$DPM_FIT_MASTER_CURVE, or build/Analysis/FitMasterCurve beside this script's checkout), otherwise
with numpy's least squares; the script says which (--fit-binary none forces numpy).
Exit codes: 0 done (every figure made or skipped with a reason), 1 a figure failed, 2 bad input.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Rectangle  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402

CV_UNIFORM, CV_MAX = 0.2, 0.9  # the paper's cv_u and cv_m
D1, P1 = 20.0, 0.5             # fixed master-curve parameters (MF in %)
MM, UM = 1e3, 1e6
DPI = 120


class BadInput(Exception):
    pass


class Skip(Exception):
    """A figure this run cannot have; the message says why."""


def number(x):
    """JSON null (NaN, an empty layer's cv) as nan."""
    return float("nan") if x is None else float(x)


def load_run(run):
    """The run's summary.json as a dict ({} if the run wrote none); run.h5 must be there."""
    summary_path, h5_path = os.path.join(run, "summary.json"), os.path.join(run, "run.h5")
    if not os.path.isfile(h5_path):
        extra = " (run.h5.part: the run is still going or was killed)" if os.path.isfile(h5_path + ".part") else ""
        raise BadInput(f"'{run}' is not a run folder (needs run.h5){extra}")
    if not os.path.isfile(summary_path):
        return {}
    try:
        with open(summary_path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise BadInput(f"cannot read '{summary_path}': {e}")


def plain(value):
    """An HDF5 attribute as a plain Python value."""
    if isinstance(value, bytes):
        value = value.decode()
    return value.item() if isinstance(value, np.generic) else value


def attributes(group):
    return {key: plain(value) for key, value in group.attrs.items()} if group is not None else {}


def run_parameters(h5, summary):
    """The driver's options: summary.json's, else the /parameters attributes of run.h5."""
    p = summary.get("parameters")
    return p if isinstance(p, dict) and p else attributes(h5.get("parameters"))


def parameter(p, key):
    """An option as a float (older run.h5 files hold them as text), None if missing or not a number."""
    try:
        return float(p[key])
    except (KeyError, TypeError, ValueError):
        return None


def is_spreading(h5, summary, p):
    return all(parameter(p, k) is not None for k in ("length", "width", "gap")) and \
        ("tool" in summary or "tool" in h5 or "layer" in h5)


def snapshot_times(h5):
    if "snapshots" not in h5:
        return []
    return sorted((float(g.attrs["time"]), name) for name, g in h5["snapshots"].items())


def read_snapshot(h5, name):
    g = h5["snapshots"][name]
    return {key: g[key][()] for key in ("position", "velocity", "diameter") if key in g}


def time_text(t):
    """A time with a unit that suits it: 45.0 ms, 3.2 us, 1.25 s."""
    a = abs(t)
    if a == 0 or a >= 1:
        return f"{t:.3g} s"
    if a >= 1e-3:
        return f"{t * 1e3:.1f} ms"
    if a >= 1e-6:
        return f"{t * 1e6:.1f} \u00b5s"
    return f"{t:.3g} s"


def save(fig, path):
    fig.savefig(path, dpi=DPI, bbox_inches="tight", pad_inches=0.06)
    plt.close(fig)
    print(f"wrote {path}")


# --- layout: axes of a given physical aspect ratio, the colour bar beside or below them -----------

def view_axes(xspan, yspan, width=10.0, max_height=5.0, colorbar_right=None, top=0.75):
    """A figure whose data axes show xspan x yspan at equal scaling (width inches wide at most),
    with a colour-bar axes on the right (tall axes) or below the x label (flat ones)."""
    height = width * yspan / xspan
    if height > max_height:
        width, height = max_height * xspan / yspan, max_height
    right = colorbar_right if colorbar_right is not None else height >= 1.8
    left, bottom = 0.8, 0.55 if right else 1.05
    fig_w = left + max(width, 4.0) + (1.15 if right else 0.3)
    fig_h = bottom + height + top
    fig = plt.figure(figsize=(fig_w, fig_h))
    ax = fig.add_axes([left / fig_w, bottom / fig_h, width / fig_w, height / fig_h])
    if right:
        cax = fig.add_axes([(left + width + 0.12) / fig_w, bottom / fig_h, 0.14 / fig_w, height / fig_h])
    else:
        bar = min(width, 5.0)
        cax = fig.add_axes([(left + width - bar) / fig_w, 0.4 / fig_h, bar / fig_w, 0.12 / fig_h])
    return fig, ax, cax, "vertical" if right else "horizontal"


def draw_spheres(ax, cax, orientation, a, b, d, colour, label, cmap="viridis", vmin=None, vmax=None):
    """Discs of true size (diameter d in the axes' data units) at (a, b), coloured by `colour`."""
    discs = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([a, b]),
                              offset_transform=ax.transData, cmap=cmap, edgecolors="none")
    discs.set_array(colour)
    discs.set_clim(vmin, vmax)
    ax.add_collection(discs)
    ax.set_aspect("equal")
    bar = ax.figure.colorbar(discs, cax=cax, orientation=orientation)
    bar.set_label(label)
    return discs


def fitted_limits(lo, hi, diameter):
    """Limits around [lo, hi] (the particles' extent) with a margin of half the largest diameter."""
    margin = max(0.03 * (hi - lo), 0.5 * diameter)
    return lo - margin, hi + margin


def widened(limits, at_least):
    """The limits widened about their middle to at least at_least."""
    lo, hi = limits
    if hi - lo < at_least:
        middle = 0.5 * (lo + hi)
        lo, hi = middle - 0.5 * at_least, middle + 0.5 * at_least
    return lo, hi


def particle_limits(pos, d, a, b):
    """Axes limits fitted to the particles' extent along coordinates a and b (mm): neither span less
    than a twentieth of the other, nor than three diameters of the largest particle."""
    big = float(d.max()) * MM
    first = fitted_limits(float((pos[:, a] - d / 2).min()) * MM, float((pos[:, a] + d / 2).max()) * MM, big)
    second = fitted_limits(float((pos[:, b] - d / 2).min()) * MM, float((pos[:, b] + d / 2).max()) * MM, big)
    span = max(first[1] - first[0], second[1] - second[0], 3 * big)
    return widened(first, max(span / 20, 3 * big)), widened(second, max(span / 20, 3 * big))


def legend_above(ax, handles, ncol=None):
    """The legend in one row above the axes' right end (it hides no particle)."""
    ax.legend(handles=handles, loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=ncol or len(handles),
              fontsize="small", frameon=False, borderaxespad=0.2, handlelength=1.5, columnspacing=1.2)


# --- the tool (run.h5 /tool, written by the spreading drivers) --------------------------------------

def tool_at(tool, t):
    """The tool's outline at time t from its /tool attributes: ('blade', x_back, x_front, z_bottom, z_top)
    or ('roller', axis_x, axis_z, radius); None if run.h5 does not describe it."""
    shape = tool.get("shape")
    start, stop, speed = tool.get("start_time", -1.0), tool.get("stop_time", -1.0), tool.get("speed", 0.0)
    moved = speed * (min(max(t, start), stop) - start) if start is not None and start >= 0 else 0.0
    if shape == "blade" and "x_front_start" in tool:
        front = tool["x_front_start"] + moved
        return ("blade", front - (tool["x_front"] - tool["x_back"]), front, tool["z_bottom"], tool["z_top"])
    if shape == "roller" and "axis_x_start" in tool:
        return ("roller", tool["axis_x_start"] + moved, tool["axis_z"], tool["radius"])
    return None


def draw_tool(ax, outline, dashed, label):
    """The tool's cross-section in x-z (mm): filled where it is now, a dashed outline where it stopped."""
    style = dict(facecolor="none", edgecolor="0.35", linestyle="--", linewidth=1.0) if dashed else \
        dict(facecolor="0.75", edgecolor="0.25", linewidth=1.0, alpha=0.9)
    if outline[0] == "blade":
        _, back, front, bottom, top = outline
        patch = Rectangle((back * MM, bottom * MM), (front - back) * MM, (top - bottom) * MM, zorder=3, **style)
    else:
        _, x, z, r = outline
        patch = Circle((x * MM, z * MM), r * MM, zorder=3, **style)
    ax.add_patch(patch)
    return Patch(label=label, **{k: v for k, v in style.items() if k != "alpha"})


# --- per-run figures ---------------------------------------------------------------------------------

def figure_phi_bar(h5, summary):
    """The phi_bar map on the layer's true aspect ratio, its colour scale on the data's range, and
    the histogram over that range."""
    layer = h5.get("layer")
    if layer is None or "phi_bar" not in layer:
        raise Skip("this run has no layer map (/layer/phi_bar in run.h5; only spreading runs have one)")
    phi, x, y = layer["phi_bar"][()], layer["x"][()] * MM, layer["y"][()] * MM
    finite = phi[np.isfinite(phi)]
    if finite.size == 0:
        raise Skip("the layer map has no finite value")
    lo, hi = float(finite.min()), float(finite.max())
    clim = (lo, hi) if hi > lo else (lo - 0.005, hi + 0.005)
    dx, dy = (x[1] - x[0] if len(x) > 1 else 1.0), (y[1] - y[0] if len(y) > 1 else 1.0)
    extent = [x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2]
    xspan, yspan = extent[1] - extent[0], extent[3] - extent[2]
    # inches: the map at true aspect over the full width, its colour bar, the histogram below
    width = 8.9
    map_h = width * yspan / xspan
    if map_h > 4.5:
        width, map_h = 4.5 * xspan / yspan, 4.5
    left, fig_w, hist_h = 0.85, 0.85 + 8.9 + 0.3, 2.4
    rows = [("hist_bottom", 0.55), ("hist", hist_h), ("gap", 0.95), ("bar", 0.13), ("bar_gap", 0.62),
            ("map", map_h), ("title", 0.5)]
    fig_h = sum(h for _, h in rows)
    at, bottom = {}, 0.0
    for name, h in rows:
        at[name] = bottom
        bottom += h
    fig = plt.figure(figsize=(fig_w, fig_h))
    ax = fig.add_axes([left / fig_w, at["map"] / fig_h, width / fig_w, map_h / fig_h])
    image = ax.imshow(phi, origin="lower", cmap="viridis", vmin=clim[0], vmax=clim[1], extent=extent,
                      interpolation="nearest")
    ax.set_aspect("equal")
    ax.set(xlabel="x [mm]", ylabel="y [mm]")
    mf, cv = 100 * number(summary.get("mass_fraction", layer.attrs.get("mass_fraction"))), \
        number(summary.get("cv", layer.attrs.get("cv")))
    ax.set_title(rf"$\bar\phi(x, y)$, the volume fraction over z in [0, H] on the layer: MF = {mf:.1f} %, "
                 rf"cv = {cv:.3f}", fontsize=11)
    bar_w = min(width, 5.0)
    cax = fig.add_axes([(left + width - bar_w) / fig_w, at["bar"] / fig_h, bar_w / fig_w, 0.13 / fig_h])
    bar = fig.colorbar(image, cax=cax, orientation="horizontal")
    bar.set_label(rf"$\bar\phi$, colour range {lo:.3f} - {hi:.3f} (min - max of the map)")
    hist = fig.add_axes([left / fig_w, at["hist"] / fig_h, 8.9 / fig_w, hist_h / fig_h])
    stored = layer.get("phi_bar_histogram_counts")
    bins = int(min(60, max(10, len(stored) if stored is not None else 40)))
    counts, edges = np.histogram(finite, bins=bins, range=clim)
    hist.bar(edges[:-1], counts / max(counts.sum(), 1), width=np.diff(edges), align="edge", color="tab:blue",
             edgecolor="white", linewidth=0.5)
    mean, std = float(finite.mean()), float(finite.std())
    mean = number(summary.get("phi_bar_mean", mean))
    std = number(summary.get("phi_bar_std", std))
    hist.axvline(mean, color="k", linestyle="--", label=rf"mean {mean:.3f}")
    hist.axvspan(mean - std, mean + std, color="0.5", alpha=0.15, label=rf"mean $\pm$ std ({std:.3f})")
    hist.set(xlabel=r"$\bar\phi$", ylabel="fraction of grid points", xlim=clim)
    hist.set_title(rf"histogram of $\bar\phi$ over its range ({finite.size} grid points, {bins} bins)", fontsize=10)
    hist.legend(fontsize="small")
    return fig


def figure_top_view(h5, summary):
    times = snapshot_times(h5)
    if not times:
        raise Skip("run.h5 has no snapshot")
    t, name = times[-1]
    s = read_snapshot(h5, name)
    pos, d = s["position"], s["diameter"]
    p = run_parameters(h5, summary)
    spreading = is_spreading(h5, summary, p)
    if spreading:
        length, width = parameter(p, "length") * MM, parameter(p, "width") * MM
        xlim, ylim = (0.0, length), (0.0, width)
    elif len(d) == 0:
        raise Skip(f"the last snapshot (t = {time_text(t)}) has no particles")
    else:
        xlim, ylim = particle_limits(pos, d, 0, 1)
    fig, ax, cax, orientation = view_axes(xlim[1] - xlim[0], ylim[1] - ylim[0])
    order = np.argsort(pos[:, 2])  # the highest particles drawn last, as seen from above
    same = len(d) > 0 and float(d.max()) == float(d.min())
    draw_spheres(ax, cax, orientation, pos[order, 0] * MM, pos[order, 1] * MM, d[order] * MM, d[order] * UM,
                 "diameter [\u00b5m]" + (f" (all {d[0] * UM:.1f})" if same else ""))
    handles = []
    if spreading and parameter(p, "layer-x-min") is not None:
        lo, hi = parameter(p, "layer-x-min") * MM, parameter(p, "layer-x-max") * MM
        ax.add_patch(Rectangle((lo, ylim[0]), hi - lo, ylim[1] - ylim[0], fill=False, edgecolor="red", linewidth=1.2,
                               zorder=3))
        handles.append(Line2D([], [], color="red", linewidth=1.2,
                              label=f"layer region x in [{lo:.2f}, {hi:.2f}] mm"))
    ax.set(xlim=xlim, ylim=ylim, xlabel="x [mm]", ylabel="y [mm]")
    what = f"{summary.get('tool', 'spreading')} run, final layer" if spreading else \
        f"{driver_name(h5, summary)}, last snapshot"
    ax.set_title(f"top view: {what} at t = {time_text(t)} ({particles(len(d))})", loc="left", fontsize=10)
    if handles:
        legend_above(ax, handles)
    return fig


def particles(n):
    return f"{n} particle" + ("" if n == 1 else "s")


def driver_name(h5, summary):
    return str(summary.get("driver") or plain(h5.attrs.get("driver", "run")))


def figure_side_view(h5, summary):
    times = snapshot_times(h5)
    if not times:
        raise Skip("run.h5 has no snapshot")
    p = run_parameters(h5, summary)
    spreading = is_spreading(h5, summary, p)
    start, end = number(summary.get("settle_end_time")), number(summary.get("spread_end_time"))
    spread_seen = spreading and start >= 0 and end > start
    wanted = 0.5 * (start + end) if spread_seen else times[-1][0]
    t, name = min(times, key=lambda item: abs(item[0] - wanted))
    s = read_snapshot(h5, name)
    pos, d = s["position"], s["diameter"]
    v = s.get("velocity", np.zeros_like(pos))
    if len(d) == 0 and not spreading:
        raise Skip(f"the snapshot at t = {time_text(t)} has no particles")
    tool = attributes(h5.get("tool"))
    now, stopped = tool_at(tool, t), tool_at(tool, float(tool.get("time", t))) if tool else None
    if spreading:
        length, gap = parameter(p, "length") * MM, parameter(p, "gap") * MM
        heap = float((pos[:, 2] + d / 2).max()) * MM if len(d) else 0.0
        xlim, zlim = (0.0, length), (0.0, max(1.08 * heap, 2.5 * gap))
    else:
        xlim, zlim = particle_limits(pos, d, 0, 2)
    fig, ax, cax, orientation = view_axes(xlim[1] - xlim[0], zlim[1] - zlim[0])
    order = np.argsort(-pos[:, 1])  # seen from y < 0: the nearest particles drawn last
    speed = np.linalg.norm(v, axis=1)[order]
    draw_spheres(ax, cax, orientation, pos[order, 0] * MM, pos[order, 2] * MM, d[order] * MM, speed, "speed [m/s]",
                 cmap="plasma", vmin=0.0, vmax=max(float(speed.max()) if len(speed) else 1.0, 1e-9))
    handles = []
    if spreading:
        ax.axhline(gap, color="0.4", linestyle=":", linewidth=1)
        handles.append(Line2D([], [], color="0.4", linestyle=":", linewidth=1,
                              label=f"gap H = {gap * 1e3:.0f} \u00b5m"))
        kind = str(tool.get("name", summary.get("tool", "tool")))
        if now is not None:
            stop_t = float(tool.get("stop_time", -1.0))
            has_stopped = stop_t >= 0 and t >= stop_t
            handles.append(draw_tool(ax, now, False, f"{kind} at t = {time_text(t)}" +
                                     (" (stopped)" if has_stopped else "")))
            if not has_stopped and stopped is not None and stopped != now:
                when = f" at t = {time_text(stop_t)}" if stop_t >= 0 else ""
                handles.append(draw_tool(ax, stopped, True, f"{kind} where it stopped{when}"))
        else:
            print("  side view without the tool: run.h5 has no /tool (written by the spreading drivers of an "
                  "older version)")
    ax.set(xlim=xlim, ylim=zlim, xlabel="x [mm]", ylabel="z [mm]")
    if spreading:
        phase = f"spreading {time_text(start)} - {time_text(end)}" if spread_seen else \
            "settling, before spreading" if not start >= 0 else f"spreading from {time_text(start)}, not finished"
        title = f"side view at t = {time_text(t)} ({phase}), {particles(len(d))}"
    else:
        title = f"side view: {driver_name(h5, summary)}, last snapshot at t = {time_text(t)} ({particles(len(d))})"
    ax.set_title(title, loc="left", fontsize=10)
    if handles:
        legend_above(ax, handles, ncol=min(len(handles), 3))
        if len(handles) > 2:  # the legend needs the space the title had on the right
            ax.set_title(title, loc="left", fontsize=10, pad=22)
    return fig


def class_counts(summary, h5, key):
    value = summary.get(key)
    if value is None and "layer" in h5 and key in h5["layer"]:
        value = h5["layer"][key][()]
    return None if value is None else np.array(value, dtype=float)


def figure_retained_psd(h5, summary):
    edges = np.array(summary.get("size_class_edges", []), dtype=float) * UM
    if len(edges) < 2 and "layer" in h5 and "size_class_edges" in h5["layer"]:
        edges = h5["layer"]["size_class_edges"][()] * UM
    if len(edges) < 2:
        raise Skip("this run has no size classes (size_class_edges in summary.json; only spreading runs have them)")
    k = len(edges) - 1
    retained = np.array([number(x) for x in summary.get("retained_fraction_by_class", [None] * k)])
    in_layer = np.array([number(x) for x in summary.get("layer_fraction_by_class", [None] * k)])
    inserted, kept, layered = (class_counts(summary, h5, key) for key in
                               ("inserted_by_class", "retained_by_class", "layer_by_class"))
    centres, widths = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    fig, ax = plt.subplots(figsize=(8, 4.8))
    if inserted is not None:
        ax.bar(centres, np.where(inserted > 0, 100.0, 0.0), width=widths * 0.96, facecolor="none", edgecolor="0.6",
               linewidth=0.8, label="inserted (100 %, count in the top row)")
    a = ax.bar(centres - widths / 4, 100 * retained, width=widths * 0.46, color="tab:blue",
               label="retained on the plate")
    b = ax.bar(centres + widths / 4, 100 * in_layer, width=widths * 0.46, color="tab:orange",
               label="in the layer region")
    for bars, counts in ((a, kept), (b, layered)):
        if counts is not None:
            ax.bar_label(bars, labels=[f"{int(c)}" for c in counts], fontsize=7, padding=1.5)
    if inserted is not None:  # a row above the bars (a class retained whole has its count at 100 %)
        for c, n in zip(centres, inserted):
            ax.text(c, 110, f"{int(n)}", ha="center", va="bottom", fontsize=7, color="0.35")
    ax.set_xticks(edges)
    ax.set_xticklabels([f"{e:.0f}" for e in edges], fontsize=8)
    ax.set(xlabel="particle diameter class [\u00b5m]", ylabel="fraction of the class's inserted particles [%]",
           ylim=(0, 117), xlim=(edges[0] - 0.3 * widths[0], edges[-1] + 0.3 * widths[-1]))
    ax.set_yticks(range(0, 101, 20))
    mf = 100 * number(summary.get("mass_fraction"))
    total = f"{int(inserted.sum())} inserted, " if inserted is not None else ""
    kept_total = f"{int(kept.sum())} retained, " if kept is not None else ""
    layer_total = f"{int(layered.sum())} in the layer" if layered is not None else ""
    ax.set_title(f"retained size classes: MF = {mf:.1f} %\n{total}{kept_total}{layer_total} "
                 f"(the numbers: particles per class)", fontsize=10, pad=24)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), fontsize="small", ncol=3, frameon=False,
              borderaxespad=0.2)
    fig.tight_layout()
    return fig


FIGURES = (("phi_bar.png", figure_phi_bar), ("top_view.png", figure_top_view), ("side_view.png", figure_side_view),
           ("retained_psd.png", figure_retained_psd))


def plot_run(run, summary):
    """The per-run figures; returns the number that failed (a skipped figure is no failure)."""
    failed = 0
    if not summary:
        print(f"{run}: no summary.json (a run that did not finish?): the figures from run.h5 alone")
    with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
        for png, make in FIGURES:
            try:
                save(make(h5, summary), os.path.join(run, png))
            except Skip as e:
                print(f"{run}: no {png}: {e}")
            except Exception as e:  # a figure that fails does not stop the others
                plt.close("all")
                print(f"{run}: no {png}: failed: {type(e).__name__}: {e}")
                failed += 1
    return failed


# --- several runs ---------------------------------------------------------------------------------

def master_curve(mf, p2, d2):
    return 1.0 / ((mf / D1) ** P1 + (mf / d2) ** p2)


def fit_with_numpy(mf, cv):
    """Levenberg-Marquardt on (p2, ln d2) with numpy's least squares; sigmas from s^2 (J^T J)^-1."""
    def residuals(x):
        return master_curve(mf, x[0], math.exp(x[1])) - cv

    def jacobian(x):
        f, b = master_curve(mf, x[0], math.exp(x[1])), (mf / math.exp(x[1])) ** x[0]
        return np.column_stack([-f * f * b * np.log(mf / math.exp(x[1])), f * f * b * x[0]])

    with np.errstate(all="ignore"):
        starts = [(p2, ld2) for p2 in np.arange(0.25, 12.01, 0.25) for ld2 in np.linspace(0, math.log(200), 61)]
        x = np.array(min(starts, key=lambda s: np.nan_to_num(np.sum(residuals(s) ** 2), nan=np.inf)))
        damping = 1e-3
        for _ in range(500):
            r, J = residuals(x), jacobian(x)
            A = np.vstack([J, math.sqrt(damping) * np.diag(np.sqrt(np.diag(J.T @ J)))])
            step = np.linalg.lstsq(A, -np.concatenate([r, np.zeros(2)]), rcond=None)[0]
            trial = x + step
            if np.sum(residuals(trial) ** 2) < np.sum(r ** 2):
                x, damping = trial, damping / 3
                if np.max(np.abs(step)) < 1e-12:
                    break
            else:
                damping *= 4
                if damping > 1e12:
                    break
    r = residuals(x)
    d2 = math.exp(x[1])
    J = jacobian(x) * np.array([1.0, 1.0 / d2])
    cov = np.sum(r ** 2) / (len(mf) - 2) * np.linalg.inv(J.T @ J)
    return {"p2": x[0], "d2": d2, "p2_sigma": math.sqrt(cov[0, 0]), "d2_sigma": math.sqrt(cov[1, 1]),
            "residual_rms": math.sqrt(np.mean(r ** 2)), "n": len(mf)}


def find_fit_binary(option):
    if option:
        return None if option == "none" else option
    candidates = [os.environ.get("DPM_FIT_MASTER_CURVE", ""),
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "Analysis", "FitMasterCurve")]
    return next((c for c in candidates if c and os.path.isfile(c) and os.access(c, os.X_OK)), None)


def fit_master_curve(runs, mf, cv, binary):
    """(fit or None, description of the method)."""
    if len(mf) < 3:
        return None, f"no fit: {len(mf)} runs with a finite cv (at least 3 needed)"
    if binary:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "fit.json")
            done = subprocess.run([binary, "--quiet", "--out", out] + runs, capture_output=True, text=True)
            if done.returncode != 0:
                return None, f"no fit: FitMasterCurve failed ({done.stderr.strip()})"
            with open(out) as f:
                return json.load(f), f"fitted by FitMasterCurve ({os.path.normpath(binary)})"
    return fit_with_numpy(np.array(mf), np.array(cv)), "fitted with numpy (no FitMasterCurve binary)"


def plot_mf_map(summaries, out):
    points = {}
    for s in summaries:
        key = (float(s["parameters"]["mu-s"]), float(s["parameters"]["mu-r"]))
        points.setdefault(key, []).append(100 * number(s.get("mass_fraction")))
    if len(points) < 3:
        print(f"mf_map.png skipped: {len(points)} distinct (mu_s, mu_r) points (a contour map needs at least 3)")
        return
    mu_s, mu_r = np.array([k[0] for k in points]), np.array([k[1] for k in points])
    mf = np.array([np.mean(v) for v in points.values()])
    fig, ax = plt.subplots(figsize=(7, 5.5))
    try:
        contours = ax.tricontourf(Triangulation(mu_s, mu_r), mf, levels=12, cmap="viridis")
    except (ValueError, RuntimeError) as e:
        plt.close(fig)
        print(f"mf_map.png skipped: the (mu_s, mu_r) points do not span an area ({e})")
        return
    fig.colorbar(contours, ax=ax, label="MF [%]")
    ax.scatter(mu_s, mu_r, c="white", edgecolors="black", s=25, zorder=3, clip_on=False)
    middle = (0.5 * (mu_s.min() + mu_s.max()), 0.5 * (mu_r.min() + mu_r.max()))
    for a, b, m in zip(mu_s, mu_r, mf):  # each MF label on the side of its point towards the middle
        right, up = a <= middle[0], b <= middle[1]
        ax.annotate(f"{m:.0f} %", (a, b), textcoords="offset points", xytext=(5 if right else -5, 5 if up else -5),
                    ha="left" if right else "right", va="bottom" if up else "top", fontsize=8,
                    bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.7))
    pad_s, pad_r = 0.04 * (mu_s.max() - mu_s.min()), 0.04 * (mu_r.max() - mu_r.min())
    ax.set(xlabel=r"sliding friction $\mu_s$", ylabel=r"rolling friction $\mu_r$",
           xlim=(mu_s.min() - pad_s, mu_s.max() + pad_s), ylim=(mu_r.min() - pad_r, mu_r.max() + pad_r),
           title=f"mass fraction MF over {len(summaries)} runs ({len(points)} points)")
    fig.tight_layout()
    save(fig, os.path.join(out, "mf_map.png"))


def plot_cv_mf(runs, summaries, out, binary):
    rows = [(r, 100 * number(s.get("mass_fraction")), number(s.get("cv")), s.get("tool", "run"))
            for r, s in zip(runs, summaries)]
    valid = [row for row in rows if row[1] > 0 and math.isfinite(row[2]) and row[2] > 0]
    fit, method = fit_master_curve([row[0] for row in valid], [row[1] for row in valid], [row[2] for row in valid],
                                   binary)
    print(f"master curve: {method}" + (f": p2 = {fit['p2']:.6g}, d2 = {fit['d2']:.6g}" if fit else ""))
    fig, ax = plt.subplots(figsize=(7, 5))
    for tool, marker in zip(sorted({row[3] for row in valid}), "osd^v<>"):
        group = [row for row in valid if row[3] == tool]
        ax.scatter([g[1] for g in group], [g[2] for g in group], marker=marker, label=tool, zorder=3)
    mf_max = max([row[1] for row in valid] + [40.0]) * 1.1
    if fit:
        curve = np.linspace(0.2, mf_max, 400)
        ax.plot(curve, master_curve(curve, fit["p2"], fit["d2"]), "k-",
                label=rf"fit: $p_2$ = {fit['p2']:.2f} $\pm$ {fit['p2_sigma']:.2f}, "
                      rf"$d_2$ = {fit['d2']:.1f} $\pm$ {fit['d2_sigma']:.1f}")
    ax.axhline(CV_UNIFORM, color="tab:green", linestyle="--", label=r"$cv_u$ = 0.2")
    ax.axhline(CV_MAX, color="tab:red", linestyle="--", label=r"$cv_m$ = 0.9")
    ax.set_yscale("log")
    ax.set(xlim=(0, mf_max), xlabel="MF [%]", ylabel="cv", title=f"cv against MF ({method.split(' (')[0]})")
    ax.title.set_fontsize(9)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save(fig, os.path.join(out, "cv_mf.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("--out", help="folder for the figures over several runs (default: the runs' common parent)")
    parser.add_argument("--fit-binary", help="path of FitMasterCurve ('none': fit with numpy)")
    args = parser.parse_args()
    try:
        summaries = [load_run(r) for r in args.runs]
    except BadInput as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2
    failed = sum(plot_run(run, summary) for run, summary in zip(args.runs, summaries))
    if len(args.runs) > 1:
        # the study figures over the spreading runs (a summary with MF and the friction options)
        study = [(r, s) for r, s in zip(args.runs, summaries)
                 if "mass_fraction" in s and all(k in (s.get("parameters") or {}) for k in ("mu-s", "mu-r"))]
        if len(study) < len(args.runs):
            print(f"mf_map.png, cv_mf.png: {len(args.runs) - len(study)} of the {len(args.runs)} runs are not "
                  f"spreading runs with a summary (left out)")
        if len(study) > 1:
            out = args.out or os.path.commonpath([os.path.abspath(r) for r, _ in study])
            os.makedirs(out, exist_ok=True)
            plot_mf_map([s for _, s in study], out)
            plot_cv_mf([r for r, _ in study], [s for _, s in study], out, find_fit_binary(args.fit_binary))
        else:
            print("no mf_map.png, cv_mf.png: they need at least 2 spreading runs")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
