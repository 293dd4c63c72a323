#!/usr/bin/python3
"""Bad input is refused: each case must exit with code 2, name the option (and the allowed range
where there is one) in its message, and leave no output folder behind.

usage: bad_input.py BIN_DIR OUT_DIR"""
import json
import os
import shutil
import struct
import subprocess
import sys

TINY = ["--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume", "0.016e-9", "--heap-x-min", "0.2e-3",
        "--heap-x-max", "0.6e-3", "--layer-x-min", "0.6e-3", "--layer-x-max", "1.5e-3"]
MAGIC = b"PowderDPM restart\n"


def expect_refusal(binary, out, args, *needles):
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([binary, "--quiet", "--out", out] + args, capture_output=True, text=True)
    message = proc.stderr.strip()
    assert proc.returncode == 2, f"{args}: exit {proc.returncode}, expected 2 ({message})"
    for needle in needles:
        assert needle in message, f"{args}: '{needle}' not in: {message}"
    assert not os.path.exists(out), f"{args}: left {out} behind"
    print(f"ok  {' '.join(args[-2:]) if args else ''}: {message}")


def expect_help_ranges(binary, *ranges):
    """--help states the range that a refusal would name, for each option given."""
    proc = subprocess.run([binary, "--help"], capture_output=True, text=True, check=True)
    text = " ".join(proc.stdout.split())  # Boost wraps the help text at any space
    for allowed in ranges:
        assert f"allowed: {allowed}" in text, f"{binary} --help does not state 'allowed: {allowed}'"
    print(f"ok  {os.path.basename(binary)} --help states the ranges")


def main():
    bin_dir, out_dir = sys.argv[1:3]
    blade = os.path.join(bin_dir, "Spreading/BladeSpreading")
    roller = os.path.join(bin_dir, "Spreading/RollerSpreading")
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, "refused")
    expect_help_ranges(blade, "0 <= mu-s <= 10", "0 < time-step-ratio <= 1", "1 <= threads <= 256")
    expect_refusal(blade, out, ["--mu-s", "-0.1"], "--mu-s", "0 <= mu-s <= 10")
    expect_refusal(blade, out, ["--mu-r", "-1"], "--mu-r", "0 <= mu-r")
    # the powder's friction against the tool and the substrate: the same range as --mu-s, --mu-r
    expect_refusal(blade, out, ["--tool-mu-s", "-0.1"], "--tool-mu-s", "0 <= tool-mu-s <= 10")
    expect_refusal(roller, out, ["--tool-mu-r", "10.5"], "--tool-mu-r", "0 <= tool-mu-r <= 10")
    expect_refusal(blade, out, ["--substrate-mu-s", "nan"], "--substrate-mu-s", "0 <= substrate-mu-s <= 10")
    expect_refusal(roller, out, ["--substrate-mu-r", "-1"], "--substrate-mu-r", "0 <= substrate-mu-r <= 10")
    # multi-layer spreading's own options (docs/multilayer.md)
    multi = os.path.join(bin_dir, "Spreading/MultiLayerSpreading")
    expect_refusal(multi, out, ["--layers", "0"], "--layers", "1 <= layers <= 1000")
    expect_refusal(multi, out, ["--tool", "spoon"], "--tool", "blade, roller")
    expect_refusal(multi, out, ["--dose-volume", "-1e-12"], "--dose-volume", "0 <= dose-volume")
    expect_refusal(multi, out, ["--return-speed", "0"], "--return-speed", "0 < return-speed <= 10")
    expect_refusal(multi, out, ["--lift-height", "0"], "--lift-height", "0 < lift-height <= 0.1")
    expect_refusal(multi, out, ["--layers", "1000", "--dose-volume", "1e-6"], "--dose-volume, --layers",
                   "at most 1e+08")
    # contact-law slots: unknown models, models that need another normal law, Hertz without a material
    wall = os.path.join(bin_dir, "SelfTests/ParticleWallImpact")
    expect_refusal(blade, out, ["--normal", "jkr"], "--normal", "linear, hertz")
    expect_refusal(blade, out, ["--rolling", "type-c"], "--rolling", "auto, spring, cdt")
    expect_refusal(blade, out, ["--normal", "hertz", "--youngs-modulus", "1e6", "--tangential", "linear"],
                   "--tangential", "'linear' needs --normal linear")
    expect_refusal(blade, out, ["--normal", "hertz", "--youngs-modulus", "1e6", "--rolling", "spring"],
                   "--rolling", "'spring' needs --normal linear")
    expect_refusal(blade, out, ["--tangential", "mindlin"], "--tangential", "'mindlin' needs --normal hertz")
    expect_refusal(blade, out, ["--cohesion", "sjkr", "--bond-number", "4"], "--cohesion", "needs --normal hertz")
    # the adhesion conventions (docs/contact-laws.md): their values, and species f_max only for the linear adhesion
    expect_refusal(blade, out, ["--adhesion-range-springs", "keep"], "--adhesion-range-springs", "drop, freeze")
    expect_refusal(wall, out, ["--adhesion-force-max", "wall"], "--adhesion-force-max", "pair, species")
    expect_refusal(blade, out, ["--normal", "hertz", "--youngs-modulus", "1e6", "--bond-number", "4",
                                "--adhesion-force-max", "species"], "--adhesion-force-max", "--cohesion sjkr")
    expect_refusal(blade, out, ["--normal", "hertz"], "--youngs-modulus", "needs Young's modulus > 0")
    expect_refusal(wall, out, ["--normal", "hertz", "--youngs-modulus", "1e9"], "--restitution", "0 < e <= 1")
    expect_refusal(wall, out, ["--normal", "hertz", "--youngs-modulus", "1e9", "--restitution", "0.5",
                               "--collision-time", "1e-6"], "--collision-time", "--normal hertz")
    expect_refusal(wall, out, ["--normal", "hertz", "--youngs-modulus", "1e9", "--restitution", "0.5",
                               "--surface-energy", "1e-3"], "--surface-energy", "--normal hertz")
    expect_refusal(wall, out, ["--cohesion-energy-density", "1e4"], "--cohesion-energy-density", "--normal hertz")
    # the dashpots' velocity (Kernel/Simulation.cpp, docs/architecture.md#the-time-step)
    expect_refusal(blade, out, ["--dashpot-velocity", "full-step"], "--dashpot-velocity", "half-step, predicted")
    expect_refusal(wall, out, ["--dashpot-velocity", ""], "--dashpot-velocity", "half-step, predicted")
    # predicted dashpots have a smaller stable step: t_c/10 is within the default's limit, not theirs
    expect_refusal(blade, out, ["--dashpot-velocity", "predicted", "--time-step-ratio", "0.1"], "--time-step-ratio",
                   "exceeds the stability limit", "with --dashpot-velocity predicted")
    expect_refusal(wall, out, ["--poisson-ratio", "0.5"], "--poisson-ratio", "< 0.5")
    expect_refusal(blade, out, ["--gap", "0"], "--gap", "0 < gap")
    expect_refusal(blade, out, ["--gap", "-1e-4"], "--gap", "0 < gap")
    expect_refusal(blade, out, ["--d10", "40e-6"], "--d10", "d10 < d50")
    expect_refusal(blade, out, ["--powder-volume", "0"], "--powder-volume", "0 < powder-volume")
    expect_refusal(blade, out, ["--preset", "huge"], "--preset", "small, paper")
    expect_refusal(blade, out, ["--time-step-ratio", "2"], "--time-step-ratio", "<= 1")
    expect_refusal(blade, out, ["--threads", "0"], "--threads", "1 <= threads")
    expect_refusal(blade, out, ["--no-such-option", "1"], "no-such-option")
    expect_refusal(blade, out, ["--config", os.path.join(out_dir, "missing.ini")], "--config", "cannot read")
    malformed = os.path.join(out_dir, "malformed.ini")
    with open(malformed, "w") as f:
        f.write("mu-s = fast\n")
    expect_refusal(blade, out, ["--config", malformed], "--config", "malformed", "mu-s")
    unknown = os.path.join(out_dir, "unknown.ini")
    with open(unknown, "w") as f:
        f.write("mu-s = 0.2\nspeed-of-light = 3e8\n")
    expect_refusal(blade, out, ["--config", unknown], "--config", "speed-of-light")
    wall_friction = os.path.join(out_dir, "wall_friction.ini")
    with open(wall_friction, "w") as f:
        f.write("mu-s = 0.2\ntool-mu-s = 20\n")
    expect_refusal(blade, out, ["--config", wall_friction], "--tool-mu-s", "0 <= tool-mu-s <= 10")
    # values inside their ranges that cannot work together: refused before any output
    expect_refusal(blade, out, ["--width", "0.161e-3"], "--skin-ratio", "periodic length along y")
    expect_refusal(blade, out, ["--insertion-packing", "1e-9"], "--insertion-packing", "allowed: at most")
    expect_refusal(blade, out, ["--powder-volume", "1"], "--powder-volume", "allowed: at most")
    expect_refusal(blade, out, ["--heap-x-max", "0.30001e-3"], "--heap-x-min, --heap-x-max", "largest diameter")
    # a time step that comes out 0, subnormal or infinite; values that are not finite
    impact = os.path.join(bin_dir, "SelfTests/ParticleWallImpact")
    expect_refusal(impact, out, ["--kn", "1e300"], "--time-step-ratio", "comes out as")
    expect_refusal(impact, out, ["--density", "1e308", "--radius", "1e5"], "--time-step-ratio", "comes out as")
    expect_refusal(impact, out, ["--collision-time", "1e-300", "--restitution", "0.5"], "--time-step-ratio")
    expect_refusal(impact, out, ["--spin", "inf"], "--spin", "any finite number")
    expect_refusal(impact, out, ["--speed", "nan"], "--speed", "0 < speed")
    expect_refusal(blade, out, ["--tool-speed", "inf"], "--tool-speed")
    # stray tokens on the command line are refused, not dropped
    expect_refusal(blade, out, ["--mu-s", "0.2", "0.3"], "unexpected argument '0.3'", "--name value")
    expect_refusal(blade, out, ["spread"], "unexpected argument 'spread'")
    expect_refusal(blade, out, ["--", "--mu-s", "5"], "unexpected argument")
    expect_refusal(blade, out, ["--force", "1"], "unexpected argument '1'", "a switch takes no value")
    expect_refusal(blade, out, ["--config", out_dir], "--config", "cannot read", "not a file")
    binary_config = os.path.join(out_dir, "binary.ini")
    with open(binary_config, "wb") as f:
        f.write(b"mu-s = 0.2\n\x00\x01\x02")
    expect_refusal(blade, out, ["--config", binary_config], "--config", "not a text file")
    nested = os.path.join(out_dir, "nested.ini")
    with open(nested, "w") as f:
        f.write("config = other.ini\nmu-s = 0.2\n")
    expect_refusal(blade, out, ["--config", nested], "--config", "names another config file")
    # a config file with a UTF-8 byte-order mark and ';' or '#' comments, as the study files allow
    commented = os.path.join(out_dir, "commented.ini")
    with open(commented, "wb") as f:
        f.write("\ufeff; the impact of test 1\n# speed in m/s\nspeed = 0.05 ; slower\nmu-s = 0.2 # friction\n".encode())
    shutil.rmtree(out, ignore_errors=True)
    done = subprocess.run([impact, "--quiet", "--out", out, "--config", commented], capture_output=True, text=True)
    assert done.returncode == 0, f"commented config: exit {done.returncode}: {done.stderr}"
    parameters = json.load(open(os.path.join(out, "summary.json")))["parameters"]
    assert parameters["speed"] == 0.05 and parameters["mu-s"] == 0.2, parameters
    shutil.rmtree(out)
    print("ok  config file with a byte-order mark and ; and # comments: read")
    expect_refusal(blade, "/proc/no-such-folder/run", TINY + ["--time-max", "1e-4"], "--out", "cannot create")

    # restart files: from another driver, another format version, a damaged one
    source = os.path.join(out_dir, "roller")
    shutil.rmtree(source, ignore_errors=True)
    subprocess.run([roller, "--quiet", "--out", source, "--time-max", "0.002", "--restart-interval", "0.001"] + TINY,
                   check=True, capture_output=True)
    restart = os.path.join(source, "run.restart")
    expect_refusal(blade, out, TINY + ["--restart", restart], "--restart", "written by driver RollerSpreading")
    data = open(restart, "rb").read()
    other_version = os.path.join(out_dir, "version.restart")
    with open(other_version, "wb") as f:
        f.write(MAGIC + struct.pack("<Q", 99) + data[len(MAGIC) + 8:])
    expect_refusal(roller, out, TINY + ["--restart", other_version], "--restart", "format version 99")
    damaged = os.path.join(out_dir, "damaged.restart")
    with open(damaged, "wb") as f:
        f.write(data[:-100] + bytes(100))
    expect_refusal(roller, out, TINY + ["--restart", damaged], "--restart", "damaged")
    expect_refusal(roller, out, TINY + ["--mu-s", "0.3", "--restart", restart], "--restart", "--mu-s")
    expect_refusal(roller, out, TINY + ["--tool-mu-s", "0.3", "--restart", restart], "--restart", "--tool-mu-s")
    expect_refusal(roller, out, TINY + ["--dashpot-velocity", "predicted", "--restart", restart], "--restart",
                   "--dashpot-velocity half-step")
    # the calibration drivers: their own options, and the powder options they share with spreading
    heap = os.path.join(bin_dir, "Calibration/AngleOfRepose")
    cup = os.path.join(bin_dir, "Calibration/ApparentDensity")
    expect_refusal(heap, out, ["--fit-low", "1.5"], "--fit-low", "0 <= fit-low <= 1")
    expect_refusal(heap, out, ["--fit-low", "0.8", "--fit-high", "0.3"], "--fit-low", "--fit-high")
    expect_refusal(heap, out, ["--width", "0.1e-3"], "--width", "twice the largest diameter")
    expect_refusal(heap, out, ["--base-mu-r", "-0.1"], "--base-mu-r", "0 <= base-mu-r <= 10")
    expect_refusal(heap, out, ["--bond-number", "4", "--surface-energy", "1e-4"], "--bond-number", "--surface-energy")
    expect_refusal(cup, out, ["--taps", "-1"], "--taps", "0 <= taps <= 100000")
    expect_refusal(cup, out, ["--tap-amplitude", "0.6e-3"], "--tap-amplitude", "--cup-height")
    expect_refusal(cup, out, ["--tap-frequency", "0"], "--tap-frequency", "0 < tap-frequency")
    expect_refusal(cup, out, ["--tap-frequency", "100"], "--tap-frequency", "throws the powder", "tap-frequency <= 70.5")
    expect_refusal(cup, out, ["--tap-mode", "shake"], "--tap-mode", "drop, sine")
    expect_refusal(cup, out, ["--collar-height", "-1e-4"], "--collar-height", "0 <= collar-height")
    expect_refusal(cup, out, ["--cup-height", "0.2e-3"], "--cup-height", "--d-max")
    expect_refusal(cup, out, ["--mu-s", "11"], "--mu-s", "0 <= mu-s <= 10")
    return 0


if __name__ == "__main__":
    sys.exit(main())
