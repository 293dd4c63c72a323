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
from matplotlib.tri import Triangulation  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
# the names other scripts (Study/study_figures.py, the tests) use from this module
from figure_common import CV_MAX, CV_UNIFORM, D1, P1, BadInput, number, parameter, plain, save  # noqa: E402,F401
from run_figures import (figure_phi_bar, figure_retained_psd, figure_side_view, figure_top_view,  # noqa: E402,F401
                         plot_run)

def load_run(run):
    """The run's summary.json as a dict ({} if the run wrote none); run.h5 must be there and open as
    HDF5 (a truncated or corrupt file is bad input: exit 2 with a message)."""
    summary_path, h5_path = os.path.join(run, "summary.json"), os.path.join(run, "run.h5")
    if not os.path.isfile(h5_path):
        extra = " (run.h5.part: the run is still going or was killed)" if os.path.isfile(h5_path + ".part") else ""
        raise BadInput(f"'{run}' is not a run folder (needs run.h5){extra}")
    try:
        with h5py.File(h5_path, "r"):
            pass
    except (OSError, ValueError) as e:  # h5py: 'truncated file', 'file signature not found', ...
        raise BadInput(f"cannot read '{h5_path}' (a truncated or corrupt HDF5 file?): {e}")
    if not os.path.exists(summary_path):
        return {}
    try:
        with open(summary_path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, ValueError, RecursionError) as e:  # ValueError: not JSON or not UTF-8
        raise BadInput(f"cannot read '{summary_path}': {type(e).__name__}: {e}")
    if not isinstance(summary, dict):
        raise BadInput(f"'{summary_path}' is not a run's summary (a JSON object), but a JSON {type(summary).__name__}")
    return summary


def study_point(summary):
    """True when the summary has what the study figures need: a numeric MF, mu-s and mu-r."""
    p = summary.get("parameters")
    return isinstance(p, dict) and all(math.isfinite(v) for v in (
        number(summary.get("mass_fraction")), number(parameter(p, "mu-s")), number(parameter(p, "mu-r"))))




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
    try:
        return fit_with_numpy(np.array(mf), np.array(cv)), "fitted with numpy (no FitMasterCurve binary)"
    except (np.linalg.LinAlgError, ValueError, ZeroDivisionError, OverflowError) as e:  # degenerate points
        return None, f"no fit: numpy's least squares failed on these points ({type(e).__name__}: {e})"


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
    rows = [(r, 100 * number(s.get("mass_fraction")), number(s.get("cv")), str(s.get("tool", "run")))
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
        study = [(r, s) for r, s in zip(args.runs, summaries) if study_point(s)]
        if len(study) < len(args.runs):
            print(f"mf_map.png, cv_mf.png: {len(args.runs) - len(study)} of the {len(args.runs)} runs are not "
                  f"spreading runs with a summary (a numeric mass_fraction, parameters mu-s and mu-r; left out)")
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
