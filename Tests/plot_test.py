#!/usr/bin/python3
"""Analysis/plot.py on a tiny blade run and on a short BouncingBall run (not a spreading run).

Blade run: the four figures per run; the phi_bar map on the layer's true aspect ratio (equal axis
scaling, limits on the layer grid) with the colour range equal to the data's range (and named in
the colour bar's label) and its histogram on that range; the top view on the plate (equal scaling);
the side view with the blade drawn where run.h5's /tool puts it at the snapshot's time and where it
stopped; the retained PSD with the particle counts per class; no overlapping text in any figure;
the /parameters attributes of run.h5 as numbers. Study figures over four runs (the tiny run and
three copies with other mu_s, mu_r, MF and cv); the master curve fitted by FitMasterCurve and,
without it, by numpy, with the same result.
BouncingBall run: side_view.png and top_view.png of the last snapshot, a one-line message (no
traceback) for each figure it cannot have, exit 0.
usage: plot_test.py BLADE_SPREADING BOUNCING_BALL PLOT_PY FIT_MASTER_CURVE SCRATCH_DIR [driver options...]"""
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np
from matplotlib.patches import Rectangle
from matplotlib.text import Text

PER_RUN = ["phi_bar.png", "top_view.png", "side_view.png", "retained_psd.png"]
STUDY = ["mf_map.png", "cv_mf.png"]
failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def png_ok(path):
    if not os.path.isfile(path):
        return False
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(path) > 1024


def plot(script, *args):
    done = subprocess.run([script, *args], capture_output=True, text=True)
    print(done.stdout + done.stderr)
    return done.returncode, done.stdout + done.stderr


def fitted(text):
    m = re.search(r"p2 = ([0-9.eE+-]+), d2 = ([0-9.eE+-]+)", text)
    return (float(m.group(1)), float(m.group(2))) if m else None


def load_module(path):
    spec = importlib.util.spec_from_file_location("analysis_plot", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def overlapping_texts(fig):
    """Pairs of visible, non-empty texts of the figure whose boxes overlap (in pixels)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts, seen = [], set()
    for ax in fig.axes:  # tick labels beyond the axis limits are not drawn
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                loc = tick.get_loc()
                if loc is None or not lo - 1e-9 * (hi - lo) <= loc <= hi + 1e-9 * (hi - lo):
                    seen.update({id(tick.label1), id(tick.label2)})
    for t in fig.findobj(Text):
        if id(t) in seen or not (t.get_visible() and t.get_text().strip()):
            continue
        seen.add(id(t))
        try:
            box = t.get_window_extent(renderer)
        except (RuntimeError, TypeError):
            continue
        if box.width > 0 and box.height > 0:
            texts.append((t.get_text(), box, t.axes))

    def overlap(a, b):
        return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1

    pairs = [(texts[i][0], texts[j][0]) for i in range(len(texts)) for j in range(i + 1, len(texts))
             if overlap(texts[i][1], texts[j][1])]
    # and no text of one axes (a tick label, a title) under another axes (a colour bar, a histogram)
    pairs += [(text, f"axes {k}") for text, box, owner in texts for k, ax in enumerate(fig.axes)
              if ax is not owner and overlap(box, ax.get_window_extent(renderer))]
    return pairs


def check_figures(plotpy, run, summary):
    """The per-run figures of the blade run built as objects, and their geometry checked."""
    with h5py.File(os.path.join(run, "run.h5"), "r") as h5:
        p = h5["parameters"].attrs
        check(isinstance(p["mu-s"], (float, np.floating)) and p["mu-s"] == summary["parameters"]["mu-s"],
              f"run.h5 /parameters mu-s is a float ({p['mu-s']!r})")
        check(isinstance(p["seed"], (int, np.integer)) and isinstance(p["cg-grid"], (int, np.integer)),
              f"run.h5 /parameters seed, cg-grid are integers ({p['seed']!r}, {p['cg-grid']!r})")
        check(isinstance(p["quiet"], (bool, np.bool_)) and isinstance(p["preset"], str),
              f"run.h5 /parameters quiet is a boolean, preset a string ({p['quiet']!r}, {p['preset']!r})")
        tool = {k: plotpy.plain(v) for k, v in h5["tool"].attrs.items()} if "tool" in h5 else {}
        length, width = summary["parameters"]["length"], summary["parameters"]["width"]
        check(tool.get("shape") == "blade" and close(tool.get("x_front", 0), length, 1e-6),
              f"run.h5 /tool: the blade, its front where it stopped at the deletion plane x = {length}: {tool}")

        fig = plotpy.figure_phi_bar(h5, summary)
        phi = h5["layer"]["phi_bar"][()]
        lo, hi = float(np.nanmin(phi)), float(np.nanmax(phi))
        ax = next(a for a in fig.axes if a.images)
        image = ax.images[0]
        fig.canvas.draw()
        box = ax.get_window_extent()
        x, y = h5["layer"]["x"][()] * 1e3, h5["layer"]["y"][()] * 1e3
        xspan, yspan = (x[-1] - x[0]) * len(x) / (len(x) - 1), (y[-1] - y[0]) * len(y) / (len(y) - 1)
        check(ax.get_aspect() == 1.0 and abs((box.width / box.height) / (xspan / yspan) - 1) < 0.02,
              f"phi_bar map: equal axis scaling, its box {box.width:.0f} x {box.height:.0f} px on the layer's "
              f"{xspan:.3f} x {yspan:.3f} mm")
        check(close(ax.get_xlim()[1] - ax.get_xlim()[0], xspan, 1e-6) and close(ax.get_ylim()[1] - ax.get_ylim()[0],
                                                                                  yspan, 1e-6),
              f"phi_bar map: axes limits on the layer grid {ax.get_xlim()}, {ax.get_ylim()}")
        check(image.get_clim() == (lo, hi), f"phi_bar colour range {image.get_clim()} = the data's range ({lo}, {hi})")
        labels = [a.get_xlabel() + a.get_ylabel() for a in fig.axes]
        check(any(f"{lo:.3f}" in label and f"{hi:.3f}" in label for label in labels),
              f"the colour bar names the range {lo:.3f} - {hi:.3f}: {labels}")
        hist = next(a for a in fig.axes if a is not ax and a.patches)
        check(hist.get_xlim() == (lo, hi), f"phi_bar histogram on the data's range: {hist.get_xlim()}")
        check(not overlapping_texts(fig), f"phi_bar: no overlapping text {overlapping_texts(fig)}")

        fig = plotpy.figure_top_view(h5, summary)
        ax = fig.axes[0]
        fig.canvas.draw()
        box = ax.get_window_extent()
        check(ax.get_xlim() == (0.0, length * 1e3) and ax.get_ylim() == (0.0, width * 1e3) and
              abs((box.width / box.height) / (length / width) - 1) < 0.02,
              f"top view: the plate {ax.get_xlim()} x {ax.get_ylim()} mm at equal scaling")
        check(not overlapping_texts(fig), f"top view: no overlapping text {overlapping_texts(fig)}")

        fig = plotpy.figure_side_view(h5, summary)
        ax = fig.axes[0]
        t = float(re.search(r"t = ([0-9.]+) ms", ax.get_title(loc="left")).group(1)) * 1e-3
        moved = tool["speed"] * (min(max(t, tool["start_time"]), tool["stop_time"]) - tool["start_time"])
        fronts = sorted(round((r.get_x() + r.get_width()) / 1e3, 9) for r in ax.patches if isinstance(r, Rectangle))
        expected = sorted({round(tool["x_front_start"] + moved, 9), round(tool["x_front"], 9)})
        check(len(fronts) == len(expected) and all(close(a, b, 1e-3) for a, b in zip(fronts, expected)),
              f"side view at t = {t}: the blade's front at {fronts} m (expected {expected}: now, where it stopped)")
        check(ax.get_aspect() == 1.0, "side view: equal axis scaling")
        check(not overlapping_texts(fig), f"side view: no overlapping text {overlapping_texts(fig)}")

        fig = plotpy.figure_retained_psd(h5, summary)
        ax = fig.axes[0]
        texts = [t.get_text() for t in ax.texts]
        wanted = [str(n) for key in ("inserted_by_class", "retained_by_class", "layer_by_class") for n in summary[key]]
        check(all(texts.count(w) >= wanted.count(w) for w in set(wanted)),
              f"retained PSD: the particle count of each class on the bars ({len(texts)} numbers)")
        check(not overlapping_texts(fig), f"retained PSD: no overlapping text {overlapping_texts(fig)}")


def main():
    driver, ball, script, fit_binary, scratch = sys.argv[1:6]
    shutil.rmtree(scratch, ignore_errors=True)
    run = os.path.join(scratch, "run")
    subprocess.run([driver, "--quiet", "--out", run, *sys.argv[6:]], check=True)
    summary = json.load(open(os.path.join(run, "summary.json")))
    check(all(k in summary for k in ("cv", "phi_bar_mean", "phi_bar_std")), "summary.json has cv, phi_bar_mean, phi_bar_std")
    check(0.0 < summary["phi_bar_mean"] < 0.64 and summary["cv"] > 0.0,
          f"phi_bar mean {summary['phi_bar_mean']:.3f}, cv {summary['cv']:.3f}")
    xdmf = os.path.join(run, "run.xdmf")
    check(os.path.isfile(xdmf) and "phi_bar" in open(xdmf).read() and "/snapshots/000000" in open(xdmf).read(),
          "run.xdmf beside run.h5, with the snapshots and the phi_bar map")
    check_figures(load_module(script), run, summary)

    # Three more runs: copies with other friction, MF and cv (on the paper's curve p2 = 3, d2 = 20.5).
    runs = [run]
    for name, mu_s, mu_r, mf in [("b", 0.5, 0.005, 0.10), ("c", 0.1, 0.5, 0.30), ("d", 0.5, 0.5, 0.05)]:
        copy = os.path.join(scratch, name)
        shutil.copytree(run, copy)
        s = dict(summary, mass_fraction=mf, cv=1.0 / ((100 * mf / 20) ** 0.5 + (100 * mf / 20.5) ** 3))
        s["parameters"] = dict(summary["parameters"], **{"mu-s": mu_s, "mu-r": mu_r})
        json.dump(s, open(os.path.join(copy, "summary.json"), "w"))
        runs.append(copy)

    code, text = plot(script, *runs, "--out", os.path.join(scratch, "study"), "--fit-binary", fit_binary)
    check(code == 0, f"plot.py on four runs exits 0 (got {code})")
    for r in runs:
        for png in PER_RUN:
            check(png_ok(os.path.join(r, png)), f"{os.path.basename(r)}/{png} is a PNG > 1 kB")
    for png in STUDY:
        check(png_ok(os.path.join(scratch, "study", png)), f"study/{png} is a PNG > 1 kB")
    check("fitted by FitMasterCurve" in text, "the master curve was fitted by the FitMasterCurve binary")
    by_binary = fitted(text)

    code, text = plot(script, *runs, "--out", os.path.join(scratch, "numpy"), "--fit-binary", "none")
    check(code == 0 and "fitted with numpy" in text, "without the binary the curve is fitted with numpy")
    check(png_ok(os.path.join(scratch, "numpy", "cv_mf.png")), "numpy/cv_mf.png is a PNG > 1 kB")
    by_numpy = fitted(text)
    check(by_binary is not None and by_numpy is not None and
          all(abs(a / b - 1) < 1e-4 for a, b in zip(by_binary, by_numpy)),
          f"numpy and FitMasterCurve agree: {by_numpy} vs {by_binary}")

    code, text = plot(script, run, runs[1], "--out", os.path.join(scratch, "two"))
    check(code == 0 and "mf_map.png skipped" in text, "two (mu_s, mu_r) points: the contour map is skipped with a message")
    code, text = plot(script, os.path.join(scratch, "no_such_run"))
    check(code == 2 and "no_such_run" in text, "a missing run folder: exit 2 naming it")

    # A run of another driver: the views of its last snapshot, a message for each figure it cannot have.
    other = os.path.join(scratch, "ball")
    subprocess.run([ball, "--quiet", "--out", other, "--time-max", "0.005"], check=True)
    code, text = plot(script, other)
    check(code == 0 and "Traceback" not in text,
          f"plot.py on a BouncingBall run exits 0 without a traceback (got {code})")
    for png in ("side_view.png", "top_view.png"):
        check(png_ok(os.path.join(other, png)), f"ball/{png} is a PNG > 1 kB")
    for png in ("phi_bar.png", "retained_psd.png"):
        lines = [line for line in text.splitlines() if f"no {png}:" in line]
        check(len(lines) == 1 and not os.path.exists(os.path.join(other, png)),
              f"ball: one line says why there is no {png}: {lines}")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
