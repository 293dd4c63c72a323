"""Gathers every case of a study into one table: results.csv and results.h5 (same columns), then
the study figures. Missing results (cv before the analysis lands, failed cases) are empty in the CSV
and NaN in the HDF5 file."""
import csv
import json
import math
import os

import case_runner

RESULTS = ["mass_fraction", "cv", "energy_balance_error", "wall_seconds", "simulated_time",
           "particles_inserted", "layer_particles", "cv_xy", "phi_bar_xy_mean", "phi_bar_mean"]
# Per layer of a multi-layer run (docs/multilayer.md, "What is measured"); its case's mass_fraction
# and cv are those of the whole bed.
LAYER_KEYS = ["mass_fraction", "cv", "slab_mass_fraction", "bed_mass_fraction", "bed_cv"]


def number(value):
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else math.nan


def numeric_factor(levels):
    try:
        [float(v) for v in levels]
        return True
    except ValueError:
        return False


def energy_balance_error(summary):
    if "energy_balance_error" in summary:
        return summary["energy_balance_error"]
    return (summary.get("energy") or {}).get("balance_error")


def layer_results(summary):
    """A multi-layer run's (MultiLayerSpreading) layers: {key: one value per layer} for LAYER_KEYS,
    or None for a single spread."""
    if not case_runner.is_multilayer(summary):
        return None
    return {key: [number(v) for v in summary["layers"].get(key) or []] for key in LAYER_KEYS}


def add_layer_columns(rows, summaries):
    """Fills layers_completed and layer_<k>_<key> (k up to the most layers of any case, NaN where a
    case has fewer) into the rows; returns those column names (none if no case has layers)."""
    count = max((len(r["_layers"]["mass_fraction"]) for r in rows if r["_layers"]), default=0)
    if not count:
        return []
    columns = ["layers_completed"]
    for row, summary in zip(rows, summaries):
        row["layers_completed"] = number(summary.get("layers_completed"))
    for k in range(1, count + 1):
        for key in LAYER_KEYS:
            column = f"layer_{k}_{key}"
            columns.append(column)
            for row in rows:
                values = (row["_layers"] or {}).get(key, [])
                row[column] = values[k - 1] if k <= len(values) else math.nan
    return columns


def class_label(lo, hi):
    return f"retained_{lo * 1e6:.3g}-{hi * 1e6:.3g}um"


def build_table(study_json):
    """Returns (columns, rows, edges, parameters): rows are dicts keyed by column; edges the
    size-class edges [m] shared by the finished cases (None if there are none or they differ)."""
    out = study_json["out"]
    factor_names = [f for f in study_json["factors"] if f != "tool"]
    numeric = {f: numeric_factor(study_json["factors"][f]) for f in factor_names}
    rows, summaries = [], []
    for entry in study_json["cases"]:
        folder = case_runner.case_dir(out, entry["name"])
        current, changed = case_runner.state(folder, entry["args"])
        summary = case_runner.read_json(os.path.join(folder, "summary.json")) if current == "finished" else None
        if changed:
            current, summary = "changed", None  # the folder holds a run with other options
        summary = summary if isinstance(summary, dict) else {}
        row = {"index": entry["index"], "case": entry["name"], "status": current,
               "tool": entry["tool"] or str(summary.get("tool", "")),
               "driver": os.path.basename(entry["driver"])}
        for f in factor_names:
            value = entry["factors"].get(f, study_json["fixed"].get(f, ""))
            row[f] = float(value) if numeric[f] and value != "" else value
        row["_layers"] = layer_results(summary)
        headline = case_runner.headline(summary)
        row["mass_fraction"] = number(headline.get("mass_fraction"))
        row["cv"] = number(headline.get("cv"))
        row["energy_balance_error"] = number(energy_balance_error(summary))
        for key in RESULTS[3:]:
            row[key] = number(summary.get(key))
        row["reason"] = case_runner.failure_reason(folder) if current == "failed" else ""
        row["_retained"] = summary.get("retained_fraction_by_class")
        row["_edges"] = summary.get("size_class_edges")
        row["_summary"] = os.path.join(folder, "summary.json")
        rows.append(row)
        summaries.append(summary)
    edge_sets = {json.dumps(r["_edges"]) for r in rows if r["_edges"]}
    edges = json.loads(edge_sets.pop()) if len(edge_sets) == 1 else None
    classes = []
    if edges:
        classes = [class_label(lo, hi) for lo, hi in zip(edges[:-1], edges[1:])]
        if len(set(classes)) != len(classes):
            classes = [f"retained_class_{i}" for i in range(len(edges) - 1)]
    for row in rows:
        values = row["_retained"] if edges and row["_edges"] == edges else None
        for i, label in enumerate(classes):
            row[label] = number(values[i]) if values else math.nan
    layered = add_layer_columns(rows, summaries)
    columns = ["index", "case", "status", "tool", "driver"] + factor_names + RESULTS + layered + classes + ["reason"]
    parameters = {}
    for i, summary in enumerate(summaries):
        for key, value in (summary.get("parameters") or {}).items():
            parameters.setdefault(key, [None] * len(rows))[i] = value
    return columns, rows, edges, parameters


def csv_value(value):
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return value


def write_csv(path, columns, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([csv_value(row[c]) for c in columns])
    os.replace(tmp, path)


def write_hdf5(path, study_json, columns, rows, edges, parameters):
    """Group `cases`: one dataset per column (the same as the CSV), `retained_fraction_by_class`
    (cases x classes); `size_class_edges` [m]; group `parameters`: every driver option per case."""
    import h5py
    import numpy as np
    tmp = path + ".tmp"
    strings = h5py.string_dtype()
    with h5py.File(tmp, "w") as f:
        f.attrs["study"] = study_json["name"]
        f.attrs["source"] = study_json.get("source", "")
        f.attrs["factors"] = json.dumps(study_json["factors"])
        f.attrs["fixed"] = json.dumps(study_json["fixed"])
        f.attrs["columns"] = json.dumps(columns)
        cases = f.create_group("cases")
        for c in columns:
            values = [row[c] for row in rows]
            if all(isinstance(v, (int, float)) for v in values):
                cases.create_dataset(c, data=np.array(values, dtype=float))
            else:
                cases.create_dataset(c, data=[str(v) for v in values], dtype=strings)
        if edges:
            f.create_dataset("size_class_edges", data=np.array(edges, dtype=float))
            retained = [[number(v) for v in row["_retained"]] if row["_edges"] == edges and row["_retained"]
                        else [math.nan] * (len(edges) - 1) for row in rows]
            cases.create_dataset("retained_fraction_by_class", data=np.array(retained, dtype=float))
        group = f.create_group("parameters")
        for key, values in parameters.items():
            if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values if v is not None):
                group.create_dataset(key, data=np.array([math.nan if v is None else v for v in values], dtype=float))
            else:
                group.create_dataset(key, data=["" if v is None else str(v) for v in values], dtype=strings)
    os.replace(tmp, path)


def collect(study_json, figures=True):
    """Writes results.csv, results.h5 and the figures into the study folder; returns the rows."""
    out = study_json["out"]
    columns, rows, edges, parameters = build_table(study_json)
    write_csv(os.path.join(out, "results.csv"), columns, rows)
    write_hdf5(os.path.join(out, "results.h5"), study_json, columns, rows, edges, parameters)
    counts = {}
    for row in rows:
        counts[row["status"]] = counts.get(row["status"], 0) + 1
    print("study: collected " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items()))
          + f" into {os.path.join(out, 'results.csv')} and results.h5")
    for row in rows:
        if row["status"] == "failed":
            print(f"  failed {row['case']}: {row['reason']}")
    if figures:
        import study_figures
        for path in study_figures.draw_all(study_json, rows, os.path.join(out, "figures")):
            print(f"  figure {path}")
    return rows
