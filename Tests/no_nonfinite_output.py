#!/usr/bin/python3
"""No output file holds NaN or inf: a blade run whose layer stays empty (cv undefined) and whose
largest size class is empty (no retained fraction) writes those values as absent, with a flag
(HDF5 attribute cv_defined = 0) or a count (inserted_by_class = 0), and as null in summary.json.

usage: no_nonfinite_output.py BLADE_DRIVER OUT_DIR"""
import json
import math
import shutil
import subprocess
import sys

import h5py
import numpy as np

driver, out = sys.argv[1:3]
shutil.rmtree(out, ignore_errors=True)
subprocess.run([driver, "--quiet", "--out", out, "--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume",
                "0.002e-9", "--heap-x-min", "0.2e-3", "--heap-x-max", "0.6e-3", "--layer-x-min", "1.2e-3",
                "--layer-x-max", "1.5e-3", "--tool-speed", "0.1", "--mu-s", "0.5", "--mu-r", "0.1",
                "--bond-number", "15"], check=True)

bad = []


def visit(name, obj):
    for key, value in obj.attrs.items():
        a = np.asarray(value)
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            bad.append(f"{name} attribute {key}")
    if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f" and not np.all(np.isfinite(obj[()])):
        bad.append(name)


with h5py.File(f"{out}/run.h5", "r") as f:
    f.visititems(visit)
    layer = f["layer"]
    assert "cv" not in layer.attrs and not layer.attrs["cv_defined"], dict(layer.attrs)
    empty = np.asarray(layer["inserted_by_class"][()]) == 0
    assert empty.any(), "the scene was meant to leave a size class empty"
    assert np.all(np.asarray(layer["retained_fraction_by_class"][()])[empty] == 0.0)
assert not bad, f"non-finite values in run.h5: {bad}"


def walk(value, path="summary"):
    if isinstance(value, dict):
        for k, v in value.items():
            walk(v, f"{path}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            walk(v, f"{path}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        bad.append(path)


summary = json.load(open(f"{out}/summary.json"), parse_constant=lambda c: float(c))
walk(summary)
assert not bad, f"non-finite values in summary.json: {bad}"
assert summary["cv"] is None, summary["cv"]
print("no NaN or inf in run.h5 or summary.json; the empty layer's cv is absent with cv_defined = 0")
