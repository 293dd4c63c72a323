#!/usr/bin/python3
"""Figures of spreading runs (Debian's python3 with h5py, numpy and matplotlib).

Per run folder (summary.json + run.h5) it writes into that folder:
  phi_bar.png       the depth-averaged volume fraction map over the layer with its histogram
  top_view.png      the final layer seen from above, particles coloured by diameter
  side_view.png     the heap in front of the tool (snapshot nearest the middle of spreading)
  retained_psd.png  the fraction of each size class retained on the plate / in the layer
Given several runs, it also writes into --out DIR:
  mf_map.png        MF over (mu_s, mu_r), a contour map of the scattered runs
  cv_mf.png         cv against MF with the fitted master curve and the cv_u = 0.2, cv_m = 0.9 lines
The master curve is fitted by the FitMasterCurve binary when it is found (--fit-binary,
$DPM_FIT_MASTER_CURVE, or build/Analysis/FitMasterCurve beside this script's checkout), otherwise
with numpy's least squares; the script says which (--fit-binary none forces numpy).
Exit codes: 0 done, 1 failed, 2 bad input.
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
from matplotlib.tri import Triangulation  # noqa: E402

CV_UNIFORM, CV_MAX = 0.2, 0.9  # the paper's cv_u and cv_m
D1, P1 = 20.0, 0.5             # fixed master-curve parameters (MF in %)
MM, UM = 1e3, 1e6


class BadInput(Exception):
    pass


def number(x):
    """JSON null (NaN, an empty layer's cv) as nan."""
    return float("nan") if x is None else float(x)


def load_run(run):
    summary_path, h5_path = os.path.join(run, "summary.json"), os.path.join(run, "run.h5")
    if not os.path.isfile(summary_path) or not os.path.isfile(h5_path):
        raise BadInput(f"'{run}' is not a run folder (needs summary.json and run.h5)")
    try:
        with open(summary_path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise BadInput(f"cannot read '{summary_path}': {e}")


def snapshot_times(h5):
    return sorted((float(g.attrs["time"]), name) for name, g in h5["snapshots"].items())


def draw_spheres(ax, a, b, d, colour, label, cmap="viridis", vmin=None, vmax=None):
    """Discs of true size (diameter d in the axes' data units) at (a, b), coloured by `colour`."""
    discs = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([a, b]),
                              offset_transform=ax.transData, cmap=cmap, edgecolors="none")
    discs.set_array(colour)
    discs.set_clim(vmin, vmax)
    ax.add_collection(discs)
    ax.set_aspect("equal")
    plt.colorbar(discs, ax=ax, label=label, fraction=0.03, pad=0.01)


def plot_phi_bar(run, h5, summary):
    layer = h5.get("layer")
    if layer is None or "phi_bar" not in layer:
        print(f"{run}: no /layer/phi_bar in run.h5 (a run before the CG analysis): phi_bar.png skipped")
        return
    phi, x, y = layer["phi_bar"][()], layer["x"][()] * MM, layer["y"][()] * MM
    counts, edges = layer["phi_bar_histogram_counts"][()], layer["phi_bar_histogram_edges"][()]
    fig = plt.figure(figsize=(10, 6.5))
    grid = fig.add_gridspec(2, 1, height_ratios=[1.3, 1])
    ax = fig.add_subplot(grid[0])
    dx, dy = (x[1] - x[0] if len(x) > 1 else 1.0), (y[1] - y[0] if len(y) > 1 else 1.0)
    image = ax.imshow(phi, origin="lower", cmap="viridis", vmin=0.0, vmax=max(0.64, float(phi.max())),
                      extent=[x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2], aspect="auto")
    fig.colorbar(image, ax=ax, label=r"$\bar\phi$")
    ax.set(xlabel="x [mm]", ylabel="y [mm]",
           title=rf"$\bar\phi(x, y)$ over z in [0, H]: MF = {100 * number(summary.get('mass_fraction')):.1f} %, "
                 rf"cv = {number(summary.get('cv')):.3f}")
    hist = fig.add_subplot(grid[1])
    total = max(counts.sum(), 1.0)
    hist.bar(edges[:-1], counts / total, width=np.diff(edges), align="edge", color="tab:blue", edgecolor="white")
    mean, std = number(summary.get("phi_bar_mean")), number(summary.get("phi_bar_std"))
    hist.axvline(mean, color="k", linestyle="--", label=rf"mean {mean:.3f}, std {std:.3f}")
    hist.set(xlabel=r"$\bar\phi$", ylabel="fraction of grid points", xlim=(edges[0], edges[-1]))
    hist.legend()
    fig.tight_layout()
    save(fig, os.path.join(run, "phi_bar.png"))


def plot_top_view(run, h5, summary):
    t, name = snapshot_times(h5)[-1]
    g = h5["snapshots"][name]
    pos, d = g["position"][()], g["diameter"][()]
    order = np.argsort(pos[:, 2])  # the highest particles drawn last, as seen from above
    p = summary["parameters"]
    length, width = p["length"] * MM, p["width"] * MM
    fig, ax = plt.subplots(figsize=(12, max(2.5, 11 * width / length + 1.5)))
    draw_spheres(ax, pos[order, 0] * MM, pos[order, 1] * MM, d[order] * MM, d[order] * UM, "diameter [um]")
    lo, hi = p["layer-x-min"] * MM, p["layer-x-max"] * MM
    ax.add_patch(plt.Rectangle((lo, 0), hi - lo, width, fill=False, edgecolor="red", linewidth=1, label="layer region"))
    ax.set(xlim=(0, length), ylim=(0, width), xlabel="x [mm]", ylabel="y [mm]",
           title=f"top view at t = {t * 1e3:.1f} ms ({len(d)} particles)")
    ax.legend(loc="upper left", fontsize="small")
    fig.tight_layout()
    save(fig, os.path.join(run, "top_view.png"))


def plot_side_view(run, h5, summary):
    times = snapshot_times(h5)
    start, end = number(summary.get("settle_end_time")), number(summary.get("spread_end_time"))
    wanted = 0.5 * (start + end) if start >= 0 and end > start else times[-1][0]
    t, name = min(times, key=lambda item: abs(item[0] - wanted))
    g = h5["snapshots"][name]
    pos, d, v = g["position"][()], g["diameter"][()], g["velocity"][()]
    order = np.argsort(-pos[:, 1])  # seen from y < 0: the nearest particles drawn last
    p = summary["parameters"]
    length, gap = p["length"] * MM, p["gap"] * MM
    top = max(float((pos[:, 2] + d / 2).max()) * MM if len(d) else gap, 2 * gap) * 1.1
    fig, ax = plt.subplots(figsize=(12, max(3.0, 11 * top / length + 1.5)))
    speed = np.linalg.norm(v, axis=1)[order]
    draw_spheres(ax, pos[order, 0] * MM, pos[order, 2] * MM, d[order] * MM, speed, "speed [m/s]", cmap="plasma",
                 vmin=0.0, vmax=max(float(speed.max()) if len(speed) else 1.0, 1e-9))
    ax.axhline(gap, color="grey", linestyle="--", linewidth=1, label=f"gap H = {gap * 1e3:.0f} um")
    ax.set(xlim=(0, length), ylim=(0, top), xlabel="x [mm]", ylabel="z [mm]",
           title=f"side view at t = {t * 1e3:.1f} ms (spreading from {start * 1e3:.1f} to {end * 1e3:.1f} ms)")
    ax.legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    save(fig, os.path.join(run, "side_view.png"))


def plot_retained_psd(run, summary):
    edges = np.array(summary.get("size_class_edges", []), dtype=float) * UM
    if len(edges) < 2:
        print(f"{run}: no size classes in summary.json: retained_psd.png skipped")
        return
    retained = np.array([number(x) for x in summary["retained_fraction_by_class"]])
    in_layer = np.array([number(x) for x in summary.get("layer_fraction_by_class", [None] * len(retained))])
    centres, widths = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.bar(centres - widths / 4, 100 * retained, width=widths / 2, label="retained on the plate")
    ax.bar(centres + widths / 4, 100 * in_layer, width=widths / 2, label="in the layer region")
    ax.set(xlabel="particle diameter [um]", ylabel="fraction of inserted particles [%]", ylim=(0, 105),
           title=f"size classes: MF = {100 * number(summary.get('mass_fraction')):.1f} %")
    ax.legend()
    fig.tight_layout()
    save(fig, os.path.join(run, "retained_psd.png"))


def save(fig, path):
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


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
    ax.scatter(mu_s, mu_r, c="white", edgecolors="black", s=25, zorder=3)
    for a, b, m in zip(mu_s, mu_r, mf):
        ax.annotate(f"{m:.0f}", (a, b), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set(xlabel=r"sliding friction $\mu_s$", ylabel=r"rolling friction $\mu_r$",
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
    ax.set(xlim=(0, mf_max), xlabel="MF [%]", ylabel="cv", title=f"cv against MF ({method})")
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
    for run, summary in zip(args.runs, summaries):
        with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
            plot_phi_bar(run, h5, summary)
            plot_top_view(run, h5, summary)
            plot_side_view(run, h5, summary)
        plot_retained_psd(run, summary)
    if len(args.runs) > 1:
        out = args.out or os.path.commonpath([os.path.abspath(r) for r in args.runs])
        os.makedirs(out, exist_ok=True)
        plot_mf_map(summaries, out)
        plot_cv_mf(args.runs, summaries, out, find_fit_binary(args.fit_binary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
