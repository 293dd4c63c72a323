"""Figures over a whole study (the paper's Figs. 9-10 and 12):

- mf_maps_<tool>.png: MF over (mu_s, mu_r), one panel per tool speed (rows) and Bo_50 (columns);
- cv_mf.png: cv against MF per tool (columns) and speed (rows), with the master curve
  cv = ((MF/d1)^p1 + (MF/d2)^p2)^-1 (MF in %, d1 = 20 and p1 = 0.5 fixed as in the paper, d2 and p2
  fitted per panel by Analysis/plot.py's fit_master_curve, i.e. FitMasterCurve), the paper's fit
  and the limits cv_u = 0.2, cv_m = 0.9; the fits go to fits.json;
- retained_psd_<tool>.png: the retained fraction per diameter class of every finished case.
"""
import importlib.util
import json
import os

from drivers import build_dir

PAPER_FITS = {"blade": (3.0, 20.5), "roller": (3.0, 23.5)}  # (p2, d2) at v_T = 10 mm/s
SOURCE_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def analysis_plot():
    """Analysis/plot.py (the per-run and multi-run figures) as a module, or None if it is missing."""
    path = os.path.join(SOURCE_DIR, "Analysis", "plot.py")
    if not os.path.isfile(path):
        return None
    spec = importlib.util.spec_from_file_location("analysis_plot", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def fit_panel(plot, rows):
    """The master-curve fit of Analysis/plot.py (FitMasterCurve of this build if built, else numpy)."""
    binary = os.path.join(build_dir(), "Analysis", "FitMasterCurve")
    binary = binary if os.access(binary, os.X_OK) else plot.find_fit_binary(None)
    # the master curve describes one layer: a multi-layer run's bed is plotted, not fitted
    layered = sum(1 for r in rows if r.get("_layers"))
    usable = [r for r in rows if r["mass_fraction"] > 0 and r["cv"] > 0 and not r.get("_layers")]
    if layered and not usable:
        return None, f"no fit: the master curve is one layer's; the {layered} multi-layer runs are plotted, not fitted"
    fit, method = plot.fit_master_curve([r["_summary"] for r in usable], [100 * r["mass_fraction"] for r in usable],
                                        [r["cv"] for r in usable], binary)
    return (dict(fit, method=method, n=len(usable)) if fit else None), method


def levels(rows, key):
    values = sorted({r[key] for r in rows if key in r and r[key] != ""}, key=lambda v: (isinstance(v, str), v))
    return values or [None]


def pick(rows, **conditions):
    return [r for r in rows if all(value is None or r.get(key.replace("_", "-")) == value
                                   for key, value in conditions.items())]


def label(value):
    return f"{value:g}" if isinstance(value, float) else str(value)


def panel_title(fixed, **values):
    """'v_T = 0.1 m/s, Bo_50 = 4' from the panel's levels, or the study's fixed options."""
    names = {"tool_speed": ("v_T", "tool-speed", " m/s"), "bond_number": ("Bo_50", "bond-number", "")}
    parts = []
    for key, value in values.items():
        symbol, option, unit = names[key]
        value = value if value is not None else fixed.get(option)
        if value is not None:
            parts.append(f"{symbol} = {label(value)}{unit}")
    return ", ".join(parts)


def mf_maps(rows, tool, path, fixed):
    """One panel per (speed, Bo_50), cells over (mu_s, mu_r) coloured by MF, MF % written inside."""
    import matplotlib.pyplot as plt
    import numpy as np
    speeds, bonds = levels(rows, "tool-speed"), levels(rows, "bond-number")
    mu_s, mu_r = levels(rows, "mu-s"), levels(rows, "mu-r")
    fig, axes = plt.subplots(len(speeds), len(bonds), figsize=(3.2 * len(bonds) + 1, 2.8 * len(speeds) + 0.6),
                             squeeze=False, constrained_layout=True)
    image = None
    for i, speed in enumerate(speeds):
        for j, bond in enumerate(bonds):
            ax = axes[i][j]
            grid = np.full((len(mu_r), len(mu_s)), np.nan)
            for r in pick(rows, tool_speed=speed, bond_number=bond):
                grid[mu_r.index(r.get("mu-r")), mu_s.index(r.get("mu-s"))] = 100 * r["mass_fraction"]
            image = ax.imshow(grid, origin="lower", cmap="turbo", vmin=0, vmax=60, aspect="auto")
            for (a, b), value in np.ndenumerate(grid):
                ax.text(b, a, "-" if np.isnan(value) else f"{value:.0f}", ha="center", va="center", fontsize=7,
                        color="black" if np.isnan(value) or 15 < value < 45 else "white")
            ax.set_xticks(range(len(mu_s)), [label(v) for v in mu_s], fontsize=7)
            ax.set_yticks(range(len(mu_r)), [label(v) for v in mu_r], fontsize=7)
            ax.set_title(panel_title(fixed, tool_speed=speed, bond_number=bond), fontsize=8)
            if i == len(speeds) - 1:
                ax.set_xlabel("mu_s")
            if j == 0:
                ax.set_ylabel("mu_r")
    fig.colorbar(image, ax=axes, label="MF [%]  (- : no result)", shrink=0.8)
    fig.suptitle(f"Mass fraction MF, {tool or 'all cases'}")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cv_mf(plot, rows, tools, path, fixed):
    """cv against MF per tool (columns) and speed (rows) with the fitted master curve; returns the fits."""
    import matplotlib.pyplot as plt
    import numpy as np
    speeds, bonds = levels(rows, "tool-speed"), levels(rows, "bond-number")
    fig, axes = plt.subplots(len(speeds), len(tools), figsize=(4.2 * len(tools), 3.2 * len(speeds)),
                             squeeze=False, constrained_layout=True)
    markers, fits = "os^vD<>ph*", {}
    curve_mf = np.logspace(-1, 2, 200)
    for i, speed in enumerate(speeds):
        for j, tool in enumerate(tools):
            ax = axes[i][j]
            panel = [r for r in pick(rows, tool_speed=speed) if r["tool"] == tool and np.isfinite(r["cv"])
                     and np.isfinite(r["mass_fraction"])]
            for k, bond in enumerate(bonds):
                points = [r for r in panel if bond is None or r.get("bond-number") == bond]
                ax.scatter([100 * r["mass_fraction"] for r in points], [r["cv"] for r in points], s=14,
                           marker=markers[k % len(markers)],
                           label=panel_title(fixed, bond_number=bond) or "cases")
            fit, method = fit_panel(plot, panel)
            name = ", ".join(p for p in (tool, panel_title(fixed, tool_speed=speed)) if p)
            fits[name] = fit or {"method": method}
            if fit:
                ax.plot(curve_mf, plot.master_curve(curve_mf, fit["p2"], fit["d2"]), "k-", lw=1.2,
                        label=f"fit d2 = {fit['d2']:.1f}, p2 = {fit['p2']:.2f}")
            if tool in PAPER_FITS:
                ax.plot(curve_mf, plot.master_curve(curve_mf, *PAPER_FITS[tool]), "k:", lw=1, label="paper (10 mm/s)")
            ax.axhline(plot.CV_UNIFORM, color="green", ls="--", lw=1)
            ax.axhline(plot.CV_MAX, color="blue", ls="--", lw=1)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlim(0.5, 100)
            ax.set_ylim(0.02, 20)
            ax.set_title(", ".join(p for p in (tool, panel_title(fixed, tool_speed=speed)) if p), fontsize=9)
            ax.set_xlabel("MF [%]")
            ax.set_ylabel("cv")
            ax.legend(fontsize=6)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return fits


def retained_psd(rows, edges, tool, path):
    import matplotlib.pyplot as plt
    centres = [1e6 * (a + b) / 2 for a, b in zip(edges[:-1], edges[1:])]
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    colours = plt.get_cmap("viridis")
    for r in rows:
        if r["status"] == "finished" and r["_retained"] and r["_edges"] == edges:
            ax.plot(centres, r["_retained"], "-o", ms=3, lw=1, color=colours(min(1.0, r["mass_fraction"] / 0.6)),
                    label=r["case"] if len(rows) <= 12 else None)
    ax.set_xlabel("diameter class centre [um]")
    ax.set_ylabel("retained fraction")
    ax.set_title(f"Retained size distribution, {tool or 'all cases'} (colour: MF, 0..60 %)", fontsize=9)
    if len(rows) <= 12:
        ax.legend(fontsize=6)
    ax.set_ylim(0, 1.05)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def draw_all(study_json, rows, folder):
    """Draws every figure the collected rows allow; returns the paths written."""
    import matplotlib
    matplotlib.use("Agg")
    import numpy as np
    os.makedirs(folder, exist_ok=True)
    for name in os.listdir(folder):  # figures of an earlier collection, which may be stale
        if name.startswith(("mf_maps_", "retained_psd_", "cv_mf")) or name == "fits.json":
            os.remove(os.path.join(folder, name))
    done = [r for r in rows if r["status"] == "finished" and np.isfinite(r["mass_fraction"])]
    if not done:
        print("  no figures: no finished case with a mass fraction")
        return []
    tools = sorted({r["tool"] for r in done})
    paths = []
    for tool in tools:
        path = os.path.join(folder, f"mf_maps_{tool or 'all'}.png")
        mf_maps([r for r in done if r["tool"] == tool], tool, path, study_json["fixed"])
        paths.append(path)
        edge_sets = {json.dumps(r["_edges"]) for r in done if r["_edges"]}
        if len(edge_sets) == 1:
            path = os.path.join(folder, f"retained_psd_{tool or 'all'}.png")
            retained_psd([r for r in done if r["tool"] == tool], json.loads(edge_sets.pop()), tool, path)
            paths.append(path)
    with_cv = [r for r in done if np.isfinite(r["cv"])]
    plot = analysis_plot() if with_cv else None
    if with_cv and plot is None:
        print("  no cv_mf.png: Analysis/plot.py (the master-curve fit) is missing")
    elif with_cv:
        path = os.path.join(folder, "cv_mf.png")
        fits = cv_mf(plot, with_cv, sorted({r["tool"] for r in with_cv}), path, study_json["fixed"])
        with open(os.path.join(folder, "fits.json"), "w") as f:
            json.dump(fits, f, indent=1)
        paths += [path, os.path.join(folder, "fits.json")]
    else:
        print("  no cv_mf.png: no case has cv in its summary.json (the layer analysis writes it)")
    return paths
