#!/usr/bin/python3
"""The verdicts of the validation study (docs/validation.md) on the paper's statements T1-T6.

  validation_report.py STUDY [--full FULL] [--out DIR]

STUDY is the folder of `Study --preset validation` (its results.csv), FULL that of
`Study --preset validation-full` (the paper's full scene at the MF_max corner; optional). Into DIR
(default: STUDY) it writes verdicts.json, verdicts.md (the table of docs/validation.md),
mf_maps.png, cv_mf.png and speed.png, and it copies the results.csv files (validation.csv,
validation-full.csv). Exit codes: 0 done, 2 bad input (a missing or malformed results.csv).

Uncertainty: the seed spread s is pooled over the points run with two seeds,
s^2 = mean((MF_a - MF_b)^2 / 2); a point of n seeds has sigma = s / sqrt(n). A difference is
resolved when it exceeds twice its sigma.
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Analysis"))
from plot import fit_with_numpy, master_curve  # noqa: E402

MU_S, MU_R = (0.05, 0.2, 0.5), (0.005, 0.1, 0.4)
LOW_S, HIGH_S, LOW_R, HIGH_R = MU_S[0], MU_S[-1], MU_R[0], MU_R[-1]
MAP_SPEED = 0.1
LINE_SPEEDS = (0.01, 0.05, MAP_SPEED)  # the speed lines of T5
MAP_PANELS = [("blade", 0.0), ("blade", 4.0), ("blade", 15.0), ("roller", 0.0), ("roller", 15.0)]
MAP_POINTS = [(s, r) for s in MU_S for r in MU_R]
PAPER_FITS = {"blade": {"p2": (3.0, 0.4), "d2": (20.5, 1.0)}, "roller": {"p2": (3.0, 0.2), "d2": (23.5, 1.0)}}
PAPER_MF_MAX = {"blade": 50.0, "roller": 60.0}  # %, the paper's summary


class BadInput(Exception):
    pass


def fixed_options(folder):
    """The options every case of the study shares ([fixed] in its study file, kept in study.json): a
    results.csv has a column only for the factors, so a scene value the study fixed is read here."""
    path = os.path.join(folder, "study.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            return json.load(f).get("fixed", {})
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: {type(e).__name__}: {e}")


def read_results(folder):
    """The finished cases of FOLDER/results.csv as dicts with float factors and results."""
    path = os.path.join(folder, "results.csv")
    if not os.path.isfile(path):
        raise BadInput(f"{path}: no results.csv (run the study, then `Study collect --out STUDY`)")
    fixed = fixed_options(folder)
    rows = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("status") != "finished":
                continue
            try:
                out = {"tool": row["tool"], "mf": 100.0 * float(row["mass_fraction"])}
                for key in ("mu-s", "mu-r", "bond-number", "tool-speed"):
                    value = row.get(key)
                    out[key] = float(value if value not in (None, "") else fixed[key])
                out["seed"] = int(float(row.get("seed") or fixed.get("seed") or 1))
                for key in ("cv", "cv_xy"):
                    out[key] = float(row[key]) if row.get(key) not in (None, "") else math.nan
            except (KeyError, ValueError) as e:
                raise BadInput(f"{path}: case {row.get('case')}: {type(e).__name__}: {e} "
                               "(neither a column of results.csv nor a fixed option in study.json)")
            rows.append(out)
    return rows


class Points:
    """MF per scene point (tool, Bo, speed, mu_s, mu_r), over seeds, with the pooled seed spread."""

    def __init__(self, rows):
        self.rows = rows
        self.seeds = {}
        for r in rows:
            self.seeds.setdefault((r["tool"], r["bond-number"], r["tool-speed"], r["mu-s"], r["mu-r"]), []).append(r["mf"])
        pairs = [v for v in self.seeds.values() if len(v) >= 2]
        self.spread = math.sqrt(np.mean([np.var(v, ddof=1) for v in pairs])) if pairs else math.nan
        self.pairs = len(pairs)

    def has(self, *key):
        return key in self.seeds

    def mean(self, *key):
        return float(np.mean(self.seeds[key])) if key in self.seeds else math.nan

    def sigma(self, *key):
        return self.spread / math.sqrt(len(self.seeds[key])) if key in self.seeds else math.nan


def difference(points, a, b):
    """(MF_a - MF_b, its sigma, resolved) for two scene points."""
    d = points.mean(*a) - points.mean(*b)
    s = math.hypot(points.sigma(*a), points.sigma(*b))
    return d, s, bool(abs(d) > 2.0 * s)


def mean_of(differences):
    """The mean of (d, sigma, resolved) differences, and its sigma."""
    return (float(np.mean([d for d, _, _ in differences])),
            math.sqrt(sum(s * s for _, s, _ in differences)) / len(differences))


def has_map(p, tool, bo):
    return all(p.has(tool, bo, MAP_SPEED, s, r) for s, r in MAP_POINTS)


def fmt(d, s):
    return f"{d:+.1f} ± {s:.1f}"


def verdict(holds, resolvable=True):
    if not resolvable:
        return "not resolvable at this size"
    return "holds" if holds else "does not hold"


def t1(p):
    """At low mu_s MF hardly depends on mu_r; at low mu_r MF falls considerably with mu_s (Bo 0)."""
    parts, ok, resolvable = [], True, True
    for tool in ("blade", "roller"):
        at = lambda s, r: (tool, 0.0, MAP_SPEED, s, r)  # noqa: E731
        if not has_map(p, tool, 0.0):
            return {"verdict": "not run", "numbers": f"{tool}: the Bo 0 map is incomplete"}
        fall, fall_s, fall_resolved = difference(p, at(LOW_S, LOW_R), at(HIGH_S, LOW_R))
        along_r = [p.mean(*at(LOW_S, r)) for r in MU_R]
        rise = max(along_r) - min(along_r)
        considerable = fall_resolved and fall > 0.2 * p.mean(*at(LOW_S, LOW_R))
        hardly = rise < 0.5 * abs(fall)
        ok = ok and considerable and hardly
        resolvable = resolvable and fall_resolved
        parts.append(f"{tool}: MF(mu_s 0.05) - MF(mu_s 0.5) at mu_r 0.005 = {fmt(fall, fall_s)} pp; "
                     f"range over mu_r at mu_s 0.05 = {rise:.1f} pp")
    return {"verdict": verdict(ok, resolvable or ok), "numbers": "; ".join(parts)}


def t2(p, full):
    """The roller gives a higher MF than the blade everywhere; MF_max about 60 % against 50 %."""
    above, below, unresolved = 0, 0, 0
    points = [(bo, s, r) for bo in (0.0, 15.0) for s, r in MAP_POINTS]
    missing = sum(not (p.has("roller", bo, MAP_SPEED, s, r) and p.has("blade", bo, MAP_SPEED, s, r))
                  for bo, s, r in points)
    if missing:
        return {"verdict": "not run", "numbers": f"{missing} of the {len(points)} points of the Bo 0 and 15 maps "
                                                 "lack one tool or both"}
    for bo, s, r in points:
        d, _, resolved = difference(p, ("roller", bo, MAP_SPEED, s, r), ("blade", bo, MAP_SPEED, s, r))
        if not resolved:
            unresolved += 1
        elif d > 0:
            above += 1
        else:
            below += 1
    mf_max = {}
    for tool in ("blade", "roller"):
        values = [p.mean(*k) for k in p.seeds if k[0] == tool] + [r["mf"] for r in full if r["tool"] == tool]
        mf_max[tool] = max(values) if values else math.nan
    numbers = (f"roller above the blade at {above} points, below at {below}, within the seed spread at "
               f"{unresolved} (Bo 0 and 15, 100 mm/s); MF_max {mf_max['roller']:.1f} % (roller) against "
               f"{mf_max['blade']:.1f} % (blade), paper about 60 and 50 %")
    return {"verdict": verdict(below == 0 and above > 0, above + below > 0), "numbers": numbers, "mf_max": mf_max}


def map_mean_difference(p, tool, bo_a, bo_b):
    """Mean over the 3 x 3 map of MF(Bo a) - MF(Bo b), its sigma, and the points that have both."""
    pairs = [((tool, bo_a, MAP_SPEED, s, r), (tool, bo_b, MAP_SPEED, s, r)) for s, r in MAP_POINTS]
    differences = [difference(p, a, b) for a, b in pairs if p.has(*a) and p.has(*b)]
    if not differences:
        return math.nan, math.nan, 0
    return (*mean_of(differences), len(differences))


def t3(p):
    """Blade: Bo 0 -> 4 barely changes MF, Bo 15 lowers it."""
    d4, s4, n4 = map_mean_difference(p, "blade", 4.0, 0.0)
    d15, s15, n15 = map_mean_difference(p, "blade", 15.0, 0.0)
    if n4 < len(MAP_POINTS) or n15 < len(MAP_POINTS):
        return {"verdict": "not run", "numbers": f"the blade's Bo maps are incomplete ({n4} and {n15} of "
                                                 f"{len(MAP_POINTS)} points compare Bo 4 and Bo 15 with Bo 0)"}
    barely = abs(d4) < 2.0 * s4 or abs(d4) < abs(d15) / 3.0
    lowers = d15 < -2.0 * s15
    return {"verdict": verdict(barely and lowers),
            "numbers": f"map mean MF(Bo 4) - MF(Bo 0) = {fmt(d4, s4)} pp ({n4} points), "
                       f"MF(Bo 15) - MF(Bo 0) = {fmt(d15, s15)} pp ({n15} points)"}


def t4(p):
    """Blade at Bo 15: mu_r lowers MF strongly, mu_s raises it."""
    at = lambda s, r: ("blade", 15.0, MAP_SPEED, s, r)  # noqa: E731
    if not has_map(p, "blade", 15.0):
        return {"verdict": "not run", "numbers": "the blade's Bo 15 map is incomplete"}
    by_r = [difference(p, at(s, HIGH_R), at(s, LOW_R)) for s in MU_S]
    by_s = [difference(p, at(HIGH_S, r), at(LOW_S, r)) for r in MU_R]
    (mean_r, sigma_r), (mean_s, sigma_s) = mean_of(by_r), mean_of(by_s)
    lowers = mean_r < -2.0 * sigma_r
    raises = mean_s > 2.0 * sigma_s
    return {"verdict": verdict(lowers and raises, abs(mean_r) > 2 * sigma_r or abs(mean_s) > 2 * sigma_s),
            "numbers": f"MF(mu_r 0.4) - MF(mu_r 0.005), mean over mu_s = {fmt(mean_r, sigma_r)} pp; "
                       f"MF(mu_s 0.5) - MF(mu_s 0.05), mean over mu_r = {fmt(mean_s, sigma_s)} pp"}


def speed_line(p, tool, bo, s, r):
    return [(v, p.mean(tool, bo, v, s, r), p.sigma(tool, bo, v, s, r)) for v in LINE_SPEEDS
            if p.has(tool, bo, v, s, r)]


def t5(p, full):
    """MF falls with speed (Bo 0); the roller at Bo 15, high mu_r, low mu_s: a higher speed raises MF."""
    blade = speed_line(p, "blade", 0.0, LOW_S, LOW_R)
    roller = speed_line(p, "roller", 15.0, LOW_S, HIGH_R)
    if len(blade) < len(LINE_SPEEDS) or len(roller) < len(LINE_SPEEDS):
        return {"verdict": "not run", "numbers": f"the speed lines are incomplete (blade {len(blade)}, roller "
                f"{len(roller)} of the {len(LINE_SPEEDS)} speeds)"}
    falls = blade[0][1] - blade[-1][1]
    falls_s = math.hypot(blade[0][2], blade[-1][2])
    rises = roller[-1][1] - roller[0][1]
    rises_s = math.hypot(roller[0][2], roller[-1][2])
    text = ("blade Bo 0 (0.05, 0.005): " + ", ".join(f"{m:.1f} %" for _, m, _ in blade) + " at "
            + ", ".join(f"{v * 1000:g}" for v, _, _ in blade) + " mm/s; roller Bo 15 (0.05, 0.4): "
            + ", ".join(f"{m:.1f} %" for _, m, _ in roller) + "; MF(slowest) - MF(fastest) blade "
            + fmt(falls, falls_s) + " pp, roller MF(fastest) - MF(slowest) " + fmt(rises, rises_s) + " pp")
    full_ok = True
    for tool in ("blade", "roller"):
        line = sorted((r["tool-speed"], r["mf"]) for r in full if r["tool"] == tool)
        if len(line) >= 2:
            text += f"; full scene {tool} " + ", ".join(f"{m:.1f} % at {v * 1000:g} mm/s" for v, m in line)
            full_ok = full_ok and line[0][1] > line[-1][1]
    ok = falls > 2 * falls_s and rises > 2 * rises_s and full_ok
    return {"verdict": verdict(ok, abs(falls) > 2 * falls_s or abs(rises) > 2 * rises_s), "numbers": text}


def curve_gradient(mf, p2, d2):
    """d cv_fit / d(p2, d2) at each MF: one row per point."""
    h, b = master_curve(mf, p2, d2), (mf / d2) ** p2
    return np.column_stack([-h * h * b * np.log(mf / d2), h * h * b * p2 / d2])


def fit(rows, key):
    mf = np.array([r["mf"] for r in rows if r["mf"] > 0 and r[key] > 0])
    cv = np.array([r[key] for r in rows if r["mf"] > 0 and r[key] > 0])
    if len(mf) < 4:
        return None
    f = fit_with_numpy(mf, cv)
    # covariance of (p2, d2) for the confidence band: s^2 (J^T J)^-1 at the solution
    J = curve_gradient(mf, f["p2"], f["d2"])
    r = master_curve(mf, f["p2"], f["d2"]) - cv
    f["cov"] = (np.sum(r ** 2) / (len(mf) - 2) * np.linalg.inv(J.T @ J)).tolist()
    return f


def band(f, mf):
    """95 % confidence band of the fitted curve (delta method on p2, d2)."""
    g = curve_gradient(mf, f["p2"], f["d2"])
    return 1.96 * np.sqrt(np.einsum("ij,jk,ik->i", g, np.array(f["cov"]), g))


def t6(rows):
    """cv against MF follows the master curve, p2 about 3, d2 about 20.5 (blade) and 23.5 (roller)."""
    fits, parts, ok = {}, [], True
    at_maps = [r for r in rows if r["tool-speed"] == MAP_SPEED]
    for tool in ("blade", "roller"):
        for key in ("cv", "cv_xy"):
            f = fit([r for r in at_maps if r["tool"] == tool], key)
            fits[f"{tool}_{key}"] = f
        f = fits[f"{tool}_cv"]
        if f is None:
            return {"verdict": "not run", "numbers": f"{tool}: too few points", "fits": fits}
        paper = PAPER_FITS[tool]
        within = all(abs(f[k] - paper[k][0]) < 2.0 * math.hypot(f[k + "_sigma"], paper[k][1]) for k in ("p2", "d2"))
        ok = ok and within
        g = fits[f"{tool}_cv_xy"]
        parts.append(f"{tool}: p2 = {f['p2']:.2f} ± {f['p2_sigma']:.2f}, d2 = {f['d2']:.1f} ± {f['d2_sigma']:.1f} "
                     f"(paper {paper['p2'][0]:g} ± {paper['p2'][1]:g}, {paper['d2'][0]:g} ± {paper['d2'][1]:g}), "
                     f"residual rms {f['residual_rms']:.3f}, {f['n']} points"
                     + (f"; with cv_xy p2 = {g['p2']:.2f}, d2 = {g['d2']:.1f}" if g else ""))
    return {"verdict": verdict(ok), "numbers": "; ".join(parts), "fits": fits}


STATEMENTS = [
    ("T1", "at low mu_s MF hardly depends on mu_r; at low mu_r MF falls considerably with mu_s"),
    ("T2", "the roller always gives a higher MF than the blade; MF_max about 60 % (roller) against 50 % (blade)"),
    ("T3", "blade: Bo 0 -> 4 barely changes MF, Bo 15 lowers it"),
    ("T4", "blade at Bo 15: mu_r lowers MF strongly, mu_s raises it"),
    ("T5", "MF falls with the spreading speed (non-cohesive); roller at Bo 15, high mu_r, low mu_s: a higher speed raises MF"),
    ("T6", "cv against MF follows the master curve, p2 about 3, d2 about 20.5 (blade) and 23.5 (roller)"),
]


def verdicts(rows, full):
    p = Points(rows)
    results = {"T1": t1(p), "T2": t2(p, full), "T3": t3(p), "T4": t4(p), "T5": t5(p, full), "T6": t6(rows)}
    return p, results


def table(p, results):
    lines = [f"Seed spread of MF: {p.spread:.2f} percentage points (pooled over {p.pairs} points run with 2 seeds).",
             "", "| | the paper says | measured here | verdict |", "|---|---|---|---|"]
    for name, text in STATEMENTS:
        lines.append(f"| {name} | {text} | {results[name]['numbers']} | **{results[name]['verdict']}** |")
    return "\n".join(lines) + "\n"


def map_tables(rows):
    """The MF maps at 100 mm/s as markdown tables: each seed's MF in %, and the first seed's cv."""
    lines = []
    for tool, bo in MAP_PANELS:
        cells = {}
        for r in sorted(rows, key=lambda r: r["seed"]):
            if (r["tool"], r["bond-number"], r["tool-speed"]) == (tool, bo, MAP_SPEED):
                cells.setdefault((r["mu-s"], r["mu-r"]), []).append(r)
        if not cells:
            continue
        lines += ["", f"{tool}, Bo {bo:g}, 100 mm/s: MF [%] of each seed (cv of the first)", "",
                  "| mu_s \\ mu_r | " + " | ".join(f"{r:g}" for r in MU_R) + " |", "|---" * (len(MU_R) + 1) + "|"]
        for s in MU_S:
            texts = []
            for r in MU_R:
                runs = cells.get((s, r), [])
                cv = f"({runs[0]['cv']:.2f})" if runs and runs[0]["cv"] > 0 else "(no layer)"
                texts.append(" / ".join(f"{x['mf']:.2f}" for x in runs) + " " + cv if runs else "")
            lines.append(f"| {s:g} | " + " | ".join(texts) + " |")
    return "\n".join(lines) + "\n"


def figure_maps(plt, p, path):
    fig, axes = plt.subplots(1, len(MAP_PANELS), figsize=(3.2 * len(MAP_PANELS), 3.4), constrained_layout=True)
    for ax, (tool, bo) in zip(axes, MAP_PANELS):
        grid = np.array([[p.mean(tool, bo, MAP_SPEED, s, r) for s in MU_S] for r in MU_R])
        image = ax.imshow(grid, origin="lower", cmap="viridis", vmin=0, vmax=60)
        for j, r in enumerate(MU_R):
            for i, s in enumerate(MU_S):
                n = len(p.seeds.get((tool, bo, MAP_SPEED, s, r), []))
                text = "" if n == 0 else f"{grid[j, i]:.1f}" + ("*" if n > 1 else "")
                ax.text(i, j, text, ha="center", va="center", color="w" if grid[j, i] < 35 else "k", fontsize=9)
        ax.set_xticks(range(len(MU_S)), [f"{s:g}" for s in MU_S])
        ax.set_yticks(range(len(MU_R)), [f"{r:g}" for r in MU_R])
        ax.set_xlabel("mu_s")
        ax.set_ylabel("mu_r")
        ax.set_title(f"{tool}, Bo_50 = {bo:g}")
    fig.colorbar(image, ax=axes, shrink=0.8, label="MF [%] (* mean of 2 seeds)")
    fig.suptitle(f"MF at 100 mm/s, 10 mm bed, 0.25 mm wide (seed spread {p.spread:.1f} pp)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure_cv_mf(plt, rows, fits, path):
    fig, axes = plt.subplots(2, 2, figsize=(10, 8), constrained_layout=True, sharex=True)
    mf = np.linspace(1.0, 65.0, 200)
    colours = {0.0: "tab:blue", 4.0: "tab:orange", 15.0: "tab:red"}
    for col, tool in enumerate(("blade", "roller")):
        for row, key in enumerate(("cv", "cv_xy")):
            ax = axes[row, col]
            points = [r for r in rows if r["tool"] == tool and r["tool-speed"] == MAP_SPEED and r[key] > 0]
            for bo, colour in colours.items():
                sel = [r for r in points if r["bond-number"] == bo]
                if sel:
                    ax.scatter([r["mf"] for r in sel], [r[key] for r in sel], s=16, c=colour, label=f"Bo_50 = {bo:g}")
            f = fits.get(f"{tool}_{key}")
            if f:
                curve, width = master_curve(mf, f["p2"], f["d2"]), band(f, mf)
                ax.plot(mf, curve, "k-", label=f"fit: p2 = {f['p2']:.2f}, d2 = {f['d2']:.1f}")
                ax.fill_between(mf, curve - width, curve + width, color="k", alpha=0.15, label="95 % band of the fit")
            paper = PAPER_FITS[tool]
            ax.plot(mf, master_curve(mf, paper["p2"][0], paper["d2"][0]), "k--",
                    label=f"paper (10 mm/s): p2 = 3, d2 = {paper['d2'][0]:g}")
            ax.axhline(0.2, color="tab:green", ls=":", lw=1)
            ax.axhline(0.9, color="tab:blue", ls=":", lw=1)
            ax.set_yscale("log")
            ax.set_ylim(0.05, 5)
            ax.set_title(f"{tool}, 100 mm/s: {'cv (the paper formula)' if key == 'cv' else 'cv_xy (mass-conserving)'}")
            ax.set_ylabel(key)
            ax.legend(fontsize=7)
        axes[1, col].set_xlabel("MF [%]")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure_speed(plt, p, full, path):
    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    for (tool, bo, s, r), style in ((("blade", 0.0, LOW_S, LOW_R), "o-"), (("roller", 15.0, LOW_S, HIGH_R), "s-")):
        line = speed_line(p, tool, bo, s, r)
        if line:
            ax.errorbar([1000 * v for v, _, _ in line], [m for _, m, _ in line], yerr=[2 * e for _, _, e in line],
                        fmt=style, capsize=3, label=f"{tool}, Bo_50 = {bo:g}, mu_s {s:g}, mu_r {r:g} (0.25 mm wide)")
    for tool, style in (("blade", "o--"), ("roller", "s--")):
        line = sorted((r["tool-speed"], r["mf"]) for r in full if r["tool"] == tool)
        if line:
            ax.plot([1000 * v for v, _ in line], [m for _, m in line], style, ms=11, mfc="none", mew=1.5,
                    label=f"{tool}, Bo_50 = 0, mu_s 0.05, mu_r 0.005, full scene (1 mm wide)")
    ax.set_xscale("log")
    ax.set_xlabel("spreading speed v_T [mm/s]")
    ax.set_ylabel("MF [%] (error bars: 2 sigma of the seed spread)")
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", help="folder of Study --preset validation")
    parser.add_argument("--full", help="folder of Study --preset validation-full")
    parser.add_argument("--out", help="folder for the verdicts and figures (default: STUDY)")
    args = parser.parse_args(argv)
    out = args.out or args.study
    try:
        rows = read_results(args.study)
        full = read_results(args.full) if args.full else []
    except BadInput as e:
        print(f"validation_report: {e}", file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    p, results = verdicts(rows, full)
    with open(os.path.join(out, "verdicts.json"), "w") as f:
        json.dump({"seed_spread_pp": p.spread, "seed_pairs": p.pairs, "cases": len(rows), "full_scene_cases": len(full),
                   "statements": results}, f, indent=1)
    markdown = table(p, results) + map_tables(rows)
    with open(os.path.join(out, "verdicts.md"), "w") as f:
        f.write(markdown)
    for source, name in ((args.study, "validation.csv"), (args.full, "validation-full.csv")):
        if source and os.path.abspath(out) != os.path.abspath(source):
            shutil.copyfile(os.path.join(source, "results.csv"), os.path.join(out, name))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure_maps(plt, p, os.path.join(out, "mf_maps.png"))
    figure_cv_mf(plt, rows, results["T6"].get("fits") or {}, os.path.join(out, "cv_mf.png"))
    figure_speed(plt, p, full, os.path.join(out, "speed.png"))
    print(markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main())
