#!/usr/bin/python3
"""The drivers' defaults of the adhesion conventions (docs/contact-laws.md): the spreading and
calibration drivers (the paper's powder) keep a pair's springs frozen in the adhesion range, as
MercuryDPM does, the other drivers drop them; f_max is per pair everywhere. Then, on the tiny blade
scene at Bo 4: the default run is bit-identical to an explicit --adhesion-range-springs freeze, and
drop gives other results (so the scene has pairs in the range that keep springs); summary.json
records both conventions.

usage: adhesion_defaults_test.py BIN_DIR OUT_DIR [tiny scene options...]"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_summary import SKIPPED, flatten  # noqa: E402

FREEZE = ["Spreading/BladeSpreading", "Spreading/RollerSpreading", "Spreading/MultiLayerSpreading",
          "Calibration/AngleOfRepose", "Calibration/ApparentDensity", "Calibration/RotatingDrum"]
DROP = ["SelfTests/ParticleWallImpact", "SelfTests/ParticleParticleCollision", "Examples/PouringOntoPlate",
        "Benchmarks/HeapBenchmark"]


def default_of(binary, option):
    text = subprocess.run([binary, "--help"], capture_output=True, text=True, check=True).stdout
    found = re.search(r"--" + re.escape(option) + r" arg \(=([^)]*)\)", text)
    assert found, f"{binary}: no --{option} in --help"
    return found.group(1)


def run(binary, out, args):
    subprocess.run([binary, "--quiet", "--overwrite", "--threads", "1", "--out", out] + args, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def results(summary):
    """The physics of a run: everything but its options and its timings."""
    return {k: v for k, v in flatten(summary).items() if k not in SKIPPED and not k.startswith("parameters.")}


def main():
    bin_dir, out_dir = sys.argv[1:3]
    scene = sys.argv[3:]
    for name, expected in [(n, "freeze") for n in FREEZE] + [(n, "drop") for n in DROP]:
        binary = os.path.join(bin_dir, name)
        got = default_of(binary, "adhesion-range-springs")
        assert got == expected, f"{name}: --adhesion-range-springs defaults to {got}, expected {expected}"
        assert default_of(binary, "adhesion-force-max") == "pair", f"{name}: --adhesion-force-max is not pair"
        print(f"ok  {name}: --adhesion-range-springs {got}, --adhesion-force-max pair")
    blade = os.path.join(bin_dir, "Spreading/BladeSpreading")
    default = run(blade, os.path.join(out_dir, "default"), scene)
    freeze = run(blade, os.path.join(out_dir, "freeze"), scene + ["--adhesion-range-springs", "freeze"])
    drop = run(blade, os.path.join(out_dir, "drop"), scene + ["--adhesion-range-springs", "drop"])
    assert default["adhesion_range_springs"] == "freeze" and drop["adhesion_range_springs"] == "drop"
    assert default["adhesion_force_max"] == "pair"
    assert results(default) == results(freeze), "the default run differs from an explicit freeze"
    differ = [k for k, v in results(default).items() if results(drop).get(k) != v]
    assert "mass_fraction" in results(default), "the blade run reports no mass_fraction"
    assert differ, "drop and freeze gave the same run: no springs were held in the adhesion range"
    print(f"ok  BladeSpreading: default = freeze bit for bit; drop differs in {len(differ)} results "
          f"(mass_fraction {drop['mass_fraction']} against {default['mass_fraction']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
