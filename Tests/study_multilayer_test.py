#!/usr/bin/python3
"""The multilayer preset (Study/presets/multilayer.ini) on the tiny scene: 2 layers with each tool at
Bo 0, 2 jobs. With [study] driver = MultiLayerSpreading the tool factor is the driver's --tool: the
blade case's summary equals the self-test MultiLayerSpreadingTiny's reference (the same options),
the roller case spread with the roller. results.csv and results.h5 hold each layer's values and the
bed's MF and cv as the case's mass_fraction and cv, as the summaries give them; the master curve
(one layer's) is not fitted to them. A driver without --tool is refused with the option named.
usage: study_multilayer_test.py SOURCE_DIR BUILD_DIR [tiny-scene options: --key value ...]"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

SOURCE, BUILD = (os.path.abspath(a) for a in sys.argv[1:3])
SCENE = sys.argv[3:]
OUT = os.path.join(BUILD, "Tests", "study", "multilayer")
STUDY = ["/usr/bin/python3", os.path.join(SOURCE, "Study", "study.py")]
ENV = dict(os.environ, DPM_BUILD_DIR=BUILD)
LAYER_KEYS = ["mass_fraction", "cv", "slab_mass_fraction", "bed_mass_fraction", "bed_cv"]


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


def as_sets(options):
    """['--width', '0.2e-3', ...] -> ['--set', 'width=0.2e-3', ...]"""
    check(len(options) % 2 == 0 and all(o.startswith("--") for o in options[::2]), f"options {options}")
    return [a for key, value in zip(options[::2], options[1::2]) for a in ("--set", f"{key[2:]}={value}")]


def same_number(text, value):
    """A CSV cell against a summary's number: equal to the bit, or empty for a missing one."""
    if not isinstance(value, (int, float)) or math.isnan(value):
        return text == ""
    return text != "" and float(text) == value


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    run = subprocess.run(STUDY + ["--preset", "multilayer", "--out", OUT, "--jobs", "2", "--set", "layers=2",
                                  "--select", "bond-number=0"] + as_sets(SCENE),
                         capture_output=True, text=True, env=ENV, timeout=1200)
    check(run.returncode == 0, f"the study exited with {run.returncode}: {run.stdout}{run.stderr}")
    check("(MF " in run.stdout, "the progress line gives no MF for a multi-layer case:\n" + run.stdout)
    summaries = {}
    for tool in ("blade", "roller"):
        with open(os.path.join(OUT, "cases", f"{tool}_bond-number0", "summary.json")) as f:
            summaries[tool] = json.load(f)
        check(summaries[tool]["tool"] == tool, f"the {tool} case spread with {summaries[tool]['tool']}")
        check(summaries[tool]["layers_completed"] == 2, f"{tool}: {summaries[tool]['layers_completed']} layers")
    reference = os.path.join(SOURCE, "Tests", "Reference", "MultiLayerSpreadingTiny.json")
    compared = subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "Tests", "compare_summary.py"), reference,
                               os.path.join(OUT, "cases", "blade_bond-number0", "summary.json")],
                              capture_output=True, text=True)
    check(compared.returncode == 0, "the blade case differs from selftest.MultiLayerSpreadingTiny:\n"
          + compared.stdout + compared.stderr)

    with open(os.path.join(OUT, "results.csv")) as f:
        rows = {r["tool"]: r for r in csv.DictReader(f)}
    check(sorted(rows) == ["blade", "roller"], f"rows {sorted(rows)}")
    for tool, row in rows.items():
        s = summaries[tool]
        check(row["driver"] == "MultiLayerSpreading", f"{tool}: driver {row['driver']}")
        check(same_number(row["mass_fraction"], s["bed"]["mass_fraction"]) and same_number(row["cv"], s["bed"]["cv"]),
              f"{tool}: mass_fraction, cv = {row['mass_fraction']}, {row['cv']}; the bed's {s['bed']}")
        check(same_number(row["layers_completed"], 2), f"{tool}: layers_completed {row['layers_completed']}")
        for k in (1, 2):
            for key in LAYER_KEYS:
                check(same_number(row[f"layer_{k}_{key}"], s["layers"][key][k - 1]),
                      f"{tool}: layer_{k}_{key} = {row[f'layer_{k}_{key}']}, the summary's {s['layers'][key][k - 1]}")
        check(0 < s["layers"]["mass_fraction"][1] != s["layers"]["mass_fraction"][0], f"{tool}: layers {s['layers']}")
    import h5py
    with h5py.File(os.path.join(OUT, "results.h5")) as f:
        check(list(f["cases/layer_2_mass_fraction"][:]) == [summaries[t]["layers"]["mass_fraction"][1]
                                                           for t in ("blade", "roller")], "results.h5 layer 2")

    with open(os.path.join(OUT, "figures", "fits.json")) as f:
        fits = json.load(f)
    check(all("multi-layer runs are plotted, not fitted" in fit["method"] for fit in fits.values()), f"fits {fits}")

    # a driver without --tool gets the tool as an option it does not have
    path = os.path.join(OUT, "blade-tool.ini")
    with open(path, "w") as f:
        f.write("[study]\ndriver = BladeSpreading\n[factors]\ntool = blade, roller\n")
    refused = subprocess.run(STUDY + [path, "--dry-run", "--out", os.path.join(OUT, "refused")],
                             capture_output=True, text=True, env=ENV)
    check(refused.returncode == 2 and "option 'tool' is not an option of BladeSpreading" in refused.stderr,
          f"exit {refused.returncode}: {refused.stderr}")
    print("multilayer preset: 2 cases, the blade's as the self-test, each layer collected")


if __name__ == "__main__":
    main()
