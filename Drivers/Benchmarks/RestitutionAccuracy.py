#!/usr/bin/python3
"""RestitutionAccuracy: what restitution error each time step costs, with either dashpot velocity.

Runs the verification drivers ParticleParticleCollision (two equal spheres, head-on) and
ParticleWallImpact (a sphere on the plane, normal impact) with the linear spring-dashpot made for
collision time t_c = 1e-5 s and restitution e (--collision-time, --restitution), at dt = t_c/20,
t_c/50 and t_c/200 (--time-step), with --dashpot-velocity half-step (the default) and predicted,
and compares the measured restitution with e (the closed form of the linear law without a
tension cut-off is exactly the e put in).

A collision's error depends on where within a step the contact begins (the "phase"): the dashpot
force jumps to 0 when the overlap returns to 0, and the last step applies it for a whole step or
not at all. Each setting is therefore run at the drivers' default start (gap 0.01 R_eff) and at
--phases starts spread over one step (the gap closes in 5 + (k + 1/2)/phases steps); the table
gives both geometries' restitution at the default start and, over their starts (the two are the
same collision in 1D but for the start), the mean error (the bias that the many collisions of a
granular flow see), the median (a typical collision) and the range. "order" is the ratio of the mean errors of two
successive time steps: for second order 6.25 from t_c/20 to t_c/50 and 16 from t_c/50 to t_c/200,
for first order 2.5 and 4.

Writes DIR/summary.json (driver "RestitutionAccuracy", rows, the command, the drivers' sha256),
DIR/table.txt and DIR/table.md. The drivers are first copied into DIR/driver/ (a rebuild during
the sweep cannot mix two builds); the runs go to DIR/runs/ (kept only with --keep-runs).
Exit codes: 0 done, 1 a run failed, 2 bad input (a message names the option).

Example:
  Drivers/Benchmarks/RestitutionAccuracy.py --out out/accuracy/restitution
"""
import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

from AccuracyCost import sha256_of  # the same record of which drivers ran
from accuracy_tables import markdown_table, plain_table

NAME = "RestitutionAccuracy"
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COLLISION_TIME = 1e-5
RADIUS, SPEED = 18.5e-6, 0.1  # the drivers' defaults
APPROACH_STEPS = 5
# driver, R_eff, and the driver's options of the geometry: the wall impact's species is made for m_eff = m,
# so a pair of its particles (which the scene does not have) is stiffer and, at strong damping with
# predicted dashpots, unstable at t_c/20; --force skips the Kernel's check of that pair
GEOMETRIES = {"pair": ("SelfTests/ParticleParticleCollision", 0.5 * RADIUS, []),
              "wall": ("SelfTests/ParticleWallImpact", RADIUS, ["--force"])}
SCHEMES = ["half-step", "predicted"]


class BadInput(Exception):
    pass


def number_list(option, low, high):
    def parse(text):
        try:
            values = [float(x) for x in text.split(",")]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r}: give numbers separated by commas")
        if not values or any(not (math.isfinite(v) and low < v <= high) for v in values) or len(set(values)) != len(values):
            raise argparse.ArgumentTypeError(f"{text!r}: each value once, {low} < value <= {high}")
        return values
    return parse


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer")
    if not 1 <= value <= 10000:
        raise argparse.ArgumentTypeError(f"{value} is out of range; allowed: 1 <= phases <= 10000")
    return value


def parse_command_line(argv):
    parser = argparse.ArgumentParser(prog=NAME, description=__doc__.split("\n\n")[0],
                                     epilog="Exit codes: 0 done, 1 a run failed, 2 bad input.")
    parser.add_argument("--out", default=os.path.join("out", NAME), metavar="DIR",
                        help="output folder: summary.json, table.txt, table.md (default out/RestitutionAccuracy)")
    parser.add_argument("--build", default=os.path.join(REPO, "build"), metavar="DIR",
                        help="build folder with Drivers/SelfTests/ (default: build/ of this checkout)")
    parser.add_argument("--ratios", type=number_list("--ratios", 0.0, 0.2), default=[0.05, 0.02, 0.005],
                        metavar="LIST", help="dt/t_c, coarse to fine (default 0.05,0.02,0.005)")
    parser.add_argument("--restitutions", type=number_list("--restitutions", 0.0, 1.0), default=[0.2, 0.9],
                        metavar="LIST", help="restitution coefficients (default 0.2,0.9)")
    parser.add_argument("--phases", type=positive_int, default=32, metavar="N",
                        help="starts spread over one step, per setting (default 32)")
    parser.add_argument("--keep-runs", action="store_true", help="keep the drivers' output in DIR/runs/")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv)
    args.drivers = {}
    for geometry, (path, _, _) in GEOMETRIES.items():
        binary = os.path.abspath(os.path.join(args.build, "Drivers", path))
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            parser.error(f"argument --build: {binary} is not an executable file (build the drivers: cmake --build build)")
        args.drivers[geometry] = binary
    if args.ratios != sorted(args.ratios, reverse=True):
        parser.error("argument --ratios: give them coarse to fine (decreasing)")
    return args


def restitution(driver, run_dir, options):
    """The driver's restitution_normal for these options."""
    shutil.rmtree(run_dir, ignore_errors=True)
    proc = subprocess.run([driver, "--quiet", "--out", run_dir, *options], capture_output=True, text=True)
    if proc.returncode == 2:
        raise BadInput(f"{os.path.basename(driver)} refused {' '.join(options)}: {proc.stderr.strip()}")
    try:
        summary = json.load(open(os.path.join(run_dir, "summary.json")))
    except (OSError, ValueError):
        summary = {}
    value = summary.get("restitution_normal")
    if proc.returncode != 0 or not summary.get("finished") or not isinstance(value, float) or summary.get("captured"):
        raise RuntimeError(f"{os.path.basename(driver)} {' '.join(options)}: exit {proc.returncode}, "
                           f"{proc.stderr.strip()[-300:]}")
    return value


def pooled_rows(rows):
    """One row per (e, dashpot velocity, step): both geometries' default starts, and the statistics
    of their errors over the starts pooled (the two are the same collision in 1D, but for the start);
    the order is the mean error of the next coarser step over this one's."""
    table = []
    for r in rows:
        key = (r["restitution"], r["dashpot_velocity"], r["ratio"])
        if any((t["restitution"], t["dashpot_velocity"], t["ratio"]) == key for t in table):
            continue
        same = [q for q in rows if (q["restitution"], q["dashpot_velocity"], q["ratio"]) == key]
        errors = [x for q in same for x in q["errors"]]
        t = {"restitution": key[0], "dashpot_velocity": key[1], "ratio": key[2], "starts": len(errors),
             "error_mean": statistics.fmean(errors), "error_median": statistics.median(errors),
             "error_min": min(errors), "error_max": max(errors)}
        for q in same:
            t[q["geometry"] + "_default_start"] = q["restitution_default_start"]
        table.append(t)
    table.sort(key=lambda t: (t["restitution"], SCHEMES.index(t["dashpot_velocity"]), -t["ratio"]))
    for t in table:
        coarser = [q for q in table if (q["restitution"], q["dashpot_velocity"]) == (t["restitution"], t["dashpot_velocity"])
                   and q["ratio"] > t["ratio"]]
        if coarser and t["error_mean"] != 0:
            q = min(coarser, key=lambda q: q["ratio"])
            t["order_ratio"], t["order_from"] = q["error_mean"] / t["error_mean"], q["ratio"]
    return table


def fmt(value, spec):
    return "-" if value is None or (isinstance(value, float) and not math.isfinite(value)) else format(value, spec)


def main(argv):
    args = parse_command_line(argv)
    out = os.path.abspath(args.out)
    runs = os.path.join(out, "runs")
    try:
        os.makedirs(runs, exist_ok=True)
    except OSError as e:
        print(f"{NAME}: error: option --out: cannot write into {args.out}: {e.strerror}", file=sys.stderr)
        return 2
    try:
        os.makedirs(os.path.join(out, "driver"), exist_ok=True)
        for geometry, binary in args.drivers.items():
            copy = os.path.join(out, "driver", os.path.basename(binary))
            shutil.copy2(binary, copy + ".tmp")
            os.replace(copy + ".tmp", copy)
            args.drivers[geometry] = copy
    except OSError as e:
        print(f"{NAME}: error: option --out: cannot write into {args.out}: {e.strerror}", file=sys.stderr)
        return 2
    started = time.time()
    rows = []
    try:
        for geometry, (_, reff, extra) in GEOMETRIES.items():
            driver = args.drivers[geometry]
            for e in args.restitutions:
                for scheme in SCHEMES:
                    for ratio in args.ratios:
                        dt = ratio * COLLISION_TIME
                        base = ["--collision-time", repr(COLLISION_TIME), "--restitution", repr(e), "--time-step",
                                repr(dt), "--dashpot-velocity", scheme, "--snapshot-interval", "0", *extra]
                        run_dir = os.path.join(runs, f"{geometry}_e{e:g}_{scheme}_{ratio:g}")
                        default = restitution(driver, run_dir, base)
                        errors = []
                        for k in range(args.phases):
                            gap = (APPROACH_STEPS + (k + 0.5) / args.phases) * SPEED * dt / reff
                            errors.append(restitution(driver, run_dir, base + ["--gap", repr(gap)]) - e)
                        row = {"geometry": geometry, "restitution": e, "dashpot_velocity": scheme, "ratio": ratio,
                               "time_step": dt, "steps_per_collision": 1.0 / ratio,
                               "restitution_default_start": default, "error_default_start": default - e,
                               "phases": args.phases, "error_mean": statistics.fmean(errors),
                               "error_median": statistics.median(errors), "error_min": min(errors),
                               "error_max": max(errors), "errors": errors}
                        rows.append(row)
                        if not args.quiet:
                            print(f"{NAME}: {geometry} e = {e:g} {scheme} t_c/{1 / ratio:g}: e = {default:.6f} "
                                  f"(default start), mean error {row['error_mean']:+.2e}", file=sys.stderr, flush=True)
    except BadInput as e:
        print(f"{NAME}: error: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:
        print(f"{NAME}: run failed: {e}", file=sys.stderr)
        return 1
    finally:
        if not args.keep_runs:
            shutil.rmtree(runs, ignore_errors=True)
    table = pooled_rows(rows)
    header = ["e", "dashpots", "dt", "pair: e, default start", "wall: e, default start",
              f"mean error ({2 * args.phases} starts)", "median", "range of the error",
              "order (mean error of the coarser step / this)"]
    body = []
    for t in table:
        order = f"{t['order_ratio']:.1f} (t_c/{1 / t['order_from']:g} to here)" if t.get("order_ratio") else ""
        body.append([f"{t['restitution']:g}", t["dashpot_velocity"], f"t_c/{1 / t['ratio']:g}",
                     f"{t['pair_default_start']:.5f}", f"{t['wall_default_start']:.5f}", fmt(t["error_mean"], "+.2e"),
                     fmt(t["error_median"], "+.2e"), f"{t['error_min']:+.2e} to {t['error_max']:+.2e}", order])
    report = {"driver": NAME, "collision_time": COLLISION_TIME, "radius": RADIUS, "speed": SPEED,
              "phases": args.phases, "rows": rows, "table": table,
              "command": [os.path.relpath(os.path.abspath(__file__))] + argv,
              "drivers_sha256": {g: sha256_of(d) for g, d in args.drivers.items()},
              "wall_seconds": time.time() - started}
    with open(os.path.join(out, "summary.json.tmp"), "w") as f:
        json.dump(report, f, indent=1, allow_nan=False)
    os.replace(os.path.join(out, "summary.json.tmp"), os.path.join(out, "summary.json"))
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(markdown_table(header, body) + "\n")
    with open(os.path.join(out, "table.txt"), "w") as f:
        f.write(plain_table(header, body) + "\n")
    print(plain_table(header, body))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
