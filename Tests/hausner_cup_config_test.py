#!/usr/bin/python3
"""Drivers/Calibration/hausner_cup.ini, the deep cup of docs/calibration.md's Hausner table: the
driver reads every line of it (a run of 1 ms with --config records each value in summary.json's
parameters), an option given on the command line wins over the file, and the cup is at least 30
D50 deep, the depth at which the table resolves the effect of cohesion.

usage: hausner_cup_config_test.py DRIVER CONFIG WORK_DIR"""
import configparser
import json
import os
import shutil
import subprocess
import sys


def parameters(driver, out, *args):
    p = subprocess.run([driver, *args, "--time-max", "1e-3", "--out", out, "--quiet"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["parameters"]


def main():
    driver, config, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    file = configparser.ConfigParser()
    with open(config) as f:
        file.read_string("[cup]\n" + f.read())
    values = dict(file["cup"])
    got = parameters(driver, os.path.join(work, "config"), "--config", config, "--bond-number", "15")
    for key, text in values.items():
        if key == "time-max":
            continue  # overridden by this test
        want = float(text)
        assert abs(got[key] - want) <= 1e-12 * abs(want), f"{key}: file {want}, run {got[key]}"
    assert got["bond-number"] == 15, got["bond-number"]
    assert got["cup-height"] >= 30 * got["d50"], (got["cup-height"], got["d50"])
    overridden = parameters(driver, os.path.join(work, "override"), "--config", config, "--taps", "7")
    assert overridden["taps"] == 7 and overridden["cup-height"] == got["cup-height"], overridden
    print(f"hausner_cup.ini: {len(values)} options read, the command line wins, cup "
          f"{got['cup-height'] / got['d50']:.1f} D50 deep")


if __name__ == "__main__":
    main()
