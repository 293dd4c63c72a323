"""The tables of Drivers/Benchmarks/AccuracyCost.py: the columns of each sweep, how a cell is
formatted, the plain and Markdown tables, and the line on the seed-to-seed spread."""
import math

# Results whose seed-to-seed spread is reported and against which differences are marked.
SPREAD_KEYS = ["mass_fraction", "cv", "max_overlap_ratio", "energy_balance_error"]


def fmt(value):
    return format(value, "g")


CELL_FORMATS = {"pct": lambda v: f"{100 * v:.2f}", "e3": lambda v: f"{v:.3g}", "e2": lambda v: f"{v:.2e}",
                "g4": lambda v: f"{v:.4g}", "f3": lambda v: f"{v:.3f}", "f1": lambda v: f"{v:.1f}",
                "int": lambda v: f"{int(v)}", "um": lambda v: f"{v * 1e6:g}"}


def cell(value, kind):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    return CELL_FORMATS.get(kind, str)(value)


COLUMNS = {
    "time-step": [("setting", "dt/t_c", "time_step_over_collision_time", "e3"), ("", "dt [s]", "time_step", "e3"),
                  ("", "steps", "steps", "int"), ("", "wall [s]", "wall_seconds", "f1"),
                  ("", "cpu [s]", "cpu_seconds", "f1"), ("", "p-steps/s", "particle_steps_per_second", "e2"),
                  ("", "p-steps/cpu-s", "particle_steps_per_cpu_second", "e2"), ("", "cost", "cost", "e3"),
                  ("", "MF [%]", "mass_fraction", "pct"), ("", "cv", "cv", "f3"),
                  ("", "max overlap", "max_overlap_ratio", "e3"), ("", "energy resid.", "energy_balance_error", "e2")],
    "skin": [("", "skin/d_min", None, None), ("", "NL builds", "neighbour_list_builds", "int"),
             ("", "steps", "steps", "int"), ("", "wall [s]", "wall_seconds", "f1"), ("", "cpu [s]", "cpu_seconds", "f1"),
             ("", "p-steps/s", "particle_steps_per_second", "e2"),
             ("", "p-steps/cpu-s", "particle_steps_per_cpu_second", "e2"), ("", "cost", "cost", "e3"),
             ("", "MF [%]", "mass_fraction", "pct"), ("", "cv", "cv", "f3"),
             ("", "max overlap", "max_overlap_ratio", "e3"), ("", "energy resid.", "energy_balance_error", "e2")],
    "cg": [("", "grid", "cg_grid", "int"), ("", "w [um]", "cg_width", "um"), ("", "cv", "cv", "g4"),
           ("", "phi_bar mean", "phi_bar_mean", "g4"), ("", "phi_bar std", "phi_bar_std", "g4"),
           ("", "MF [%]", "mass_fraction", "pct"), ("", "wall [s]", "wall_seconds", "f1"),
           ("", "cpu [s]", "cpu_seconds", "f1")],
}


def table_rows(sweep, rows, seeds_spread):
    header = ["setting"] + [c[1] for c in COLUMNS[sweep]]
    body = []
    for row in rows:
        line = [row["setting"] + (" (ref)" if row["reference"] else "") + ("" if row.get("finished") else " STOPPED")]
        for _, title, key, kind in COLUMNS[sweep]:
            if key is None:
                line.append(fmt(row["options"]["skin-ratio"]))
                continue
            text = cell(row.get(key), kind)
            if key in SPREAD_KEYS and not row["reference"] and row.get("beyond_chaos", {}).get(key):
                text += "*"
            line.append(text)
        body.append(line)
    return header, body


def plain_table(header, body):
    widths = [max(len(r[i]) for r in [header] + body) for i in range(len(header))]
    lines = ["  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(header, widths)))]
    lines.append("  ".join("-" * w for w in widths))
    for r in body:
        lines.append("  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))))
    return "\n".join(lines)


def markdown_table(header, body):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines)


def spread_text(s, shown):
    if not s:
        return "seed-to-seed spread: no other seeds run (--seeds none)"
    parts = []
    for key, label, scale, unit in [("mass_fraction", "MF", 100, " %"), ("cv", "cv", 1, ""),
                                    ("max_overlap_ratio", "max overlap", 1, ""),
                                    ("energy_balance_error", "energy resid.", 1, "")]:
        sp = s.get(key)
        if sp and key in shown:
            vals = " / ".join(f"{v * scale:.3g}" for v in sp["values"])
            parts.append(f"{label} {vals}{unit} (range {sp['range'] * scale:.3g}{unit}, std {sp['std'] * scale:.3g}{unit})")
    return (f"seed-to-seed spread at the reference setting (seeds {', '.join(str(x) for x in s['seeds'])}): "
            + "; ".join(parts) + ". '*': differs from the reference by more than that range (a hint, not a test: "
            f"{len(s['seeds'])} seeds give only a rough range; rerun a marked setting with other seeds to be sure).")
