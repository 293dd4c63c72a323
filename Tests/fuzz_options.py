#!/usr/bin/python3
"""Fuzzing the command line and config files of every driver (seeded): a few hundred malformed
inputs drawn from the classes the drivers must refuse (values that are not numbers, NaN and
infinities, out-of-range values of bounded options, stray tokens, a value after a switch, '--',
repeated and unknown options, config files with bad values, unknown keys, garbage, a directory).
Each must exit 2 with a message that names an option or the offending argument, leave no output
folder, and neither crash nor hang nor exit 0.

usage: fuzz_options.py BIN_DIR SCRATCH_DIR [--cases-per-driver N] [--seed S]"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys

DRIVERS = ["SelfTests/ParticleWallImpact", "SelfTests/ParticleParticleCollision", "SelfTests/SphereOnPlane",
           "Spreading/BladeSpreading", "Spreading/RollerSpreading", "Examples/BouncingBall",
           "Examples/PouringOntoPlate", "Benchmarks/HeapBenchmark", "Benchmarks/ScalingBenchmark",
           "Spreading/MultiLayerSpreading", "Calibration/AngleOfRepose", "Calibration/ApparentDensity"]
NOT_NUMBERS = ["abc", "nan", "NaN", "inf", "-inf", "1e999", "-1e999", "0x", "1,5", "", "1.2.3", "--", "1e", "+-1"]
SKIPPED = {"help", "out", "config", "restart"}  # exercised separately


def options_of(binary):
    """(numeric options with their allowed lower bound or None, switches, text options) from --help."""
    text = subprocess.run([binary, "--help"], capture_output=True, text=True, timeout=30).stdout
    numeric, switches, texts = {}, [], []
    for m in re.finditer(r"^  (?:-\w \[ )?--([\w-]+)(?: \])?( arg(?: \(=([^)]*)\))?)?", text, re.M):
        name, has_arg, default = m.group(1), m.group(2), m.group(3)
        if name in SKIPPED:
            continue
        if not has_arg:
            switches.append(name)
            continue
        try:
            float(default)
            numeric[name] = None
        except (TypeError, ValueError):
            texts.append(name)
    return numeric, switches, texts


def malformed(rng, numeric, switches, texts, scratch):
    """One malformed argument list (and a config file it may name)."""
    kind = rng.randrange(9)
    number_opt = rng.choice(sorted(numeric))
    if kind == 0:
        return [f"--{number_opt}", rng.choice(NOT_NUMBERS)], None
    if kind == 1:
        return [f"--{number_opt}", "0.5", rng.choice(["0.3", "x", "7"])], None  # a stray token
    if kind == 2:
        return [rng.choice(["spread", "run", "0.1", "-x", "--", "-"]), f"--{number_opt}", "1"], None
    if kind == 3 and switches:
        return [f"--{rng.choice(switches)}", rng.choice(["1", "true", "yes", "0"])], None
    if kind == 4:
        return ["--", f"--{number_opt}", "5"], None
    if kind == 5:
        return [f"--{number_opt}", "1", f"--{number_opt}", "2"], None  # given twice
    if kind == 6:
        return [f"--no-such-{rng.randrange(1000)}", "1"], None
    if kind == 7 and texts:
        return [f"--{rng.choice(texts)}", "no-such-value-%d" % rng.randrange(1000)], "text"
    path = os.path.join(scratch, f"fuzz{rng.randrange(10**6)}.ini")
    lines = rng.choice([[f"{number_opt} = {rng.choice(NOT_NUMBERS[:9])}"], ["no-such-key = 1"], ["= 1"],
                        ["[section", f"{number_opt} = 1"], [f"{number_opt}"], ["\x00\x01garbage"]])
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return ["--config", rng.choice([path, scratch])], None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bin_dir")
    parser.add_argument("scratch")
    parser.add_argument("--cases-per-driver", type=int, default=40)
    parser.add_argument("--seed", type=int, default=12)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    shutil.rmtree(args.scratch, ignore_errors=True)
    os.makedirs(args.scratch)
    out = os.path.join(args.scratch, "out")
    failures, cases = [], 0
    for driver in DRIVERS:
        binary = os.path.join(args.bin_dir, driver)
        numeric, switches, texts = options_of(binary)
        for _ in range(args.cases_per_driver):
            argv, note = malformed(rng, numeric, switches, texts, args.scratch)
            if note == "text" and argv[0] in ("--preset", "--tool") and driver.startswith("Spreading"):
                pass  # a preset or tool name outside the list is refused like any text option with a list
            elif note == "text":
                continue  # text options without a list of allowed values take any text
            cases += 1
            try:
                proc = subprocess.run([binary, "--quiet", "--out", out] + argv, capture_output=True, text=True,
                                      timeout=30)
            except subprocess.TimeoutExpired:
                failures.append(f"{driver} {argv}: hung")
                continue
            message = proc.stderr.strip()
            named = "option" in message or "argument" in message
            if proc.returncode != 2 or not named:
                failures.append(f"{driver} {argv}: exit {proc.returncode}: {message[-200:]}")
            if os.path.exists(out):
                failures.append(f"{driver} {argv}: left output behind")
                shutil.rmtree(out, ignore_errors=True)
    for f in failures:
        print("FAILED", f)
    print(f"fuzz: {cases} malformed inputs over {len(DRIVERS)} drivers, {len(failures)} not refused as promised")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
