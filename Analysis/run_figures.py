#!/usr/bin/python3
"""The figures of one run (Analysis/plot.py RUN_DIR): phi_bar map, top and side views, retained PSD,
or the generic views of any driver's run."""
import os

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Rectangle  # noqa: E402

from figure_common import MM, UM, Skip, number, parameter, plain, save  # noqa: E402


def attributes(group):
    return {key: plain(value) for key, value in group.attrs.items()} if group is not None else {}


def run_parameters(h5, summary):
    """The driver's options: summary.json's, else the /parameters attributes of run.h5."""
    p = summary.get("parameters")
    return p if isinstance(p, dict) and p else attributes(h5.get("parameters"))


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
    try:
        h5 = h5py.File(os.path.join(run, "run.h5"), "r")
    except (OSError, ValueError) as e:  # replaced or truncated since load_run looked at it
        print(f"{run}: no figures: cannot read run.h5: {e}")
        return len(FIGURES)
    with h5:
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
