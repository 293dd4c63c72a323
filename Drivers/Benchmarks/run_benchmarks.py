#!/usr/bin/python3
"""Runs the benchmarks several times and prints the medians of particle-steps per second, with
each variant's ratio to the full-physics heap (what each effect costs) and to one thread.
With --compare OTHER_BUILD each heap variant runs in turn with both builds (A B A B ...) and the
table gives both medians and the median of the pairwise ratios BUILD_DIR / OTHER_BUILD.

usage: run_benchmarks.py BUILD_DIR [--repeat N] [--heap FILE] [--out DIR] [--only heap|hertz|scaling]
                         [--compare OTHER_BUILD]"""
import argparse
import json
import os
import statistics
import subprocess
import sys


# The heap benchmark's time step with the linear law (t_c/20 of the smallest pair): the Hertz
# variants run at the same step, so that the rates compare the same simulated time.
HEAP_TIME_STEP = "2.4240665005134336e-07"
HERTZ = ["--normal", "hertz", "--youngs-modulus", "1.4e6", "--time-step", HEAP_TIME_STEP]
HEAP_VARIANTS = [("full physics, 1 thread", ["--threads", "1"]),
                 ("full physics, 2 threads", ["--threads", "2"]),
                 ("no adhesion", ["--threads", "1", "--bond-number", "0"]),
                 ("no adhesion, no rolling", ["--threads", "1", "--bond-number", "0", "--mu-r", "0"]),
                 ("no friction, no adhesion", ["--threads", "1", "--bond-number", "0", "--mu-r", "0", "--mu-s", "0"])]
HERTZ_VARIANTS = [("linear, same step, 1 thread", ["--threads", "1", "--time-step", HEAP_TIME_STEP]),
                  ("Hertz-Mindlin+CDT+SJKR, 1 thread", ["--threads", "1"] + HERTZ),
                  ("Hertz-Mindlin+CDT+SJKR, 2 threads", ["--threads", "2"] + HERTZ),
                  ("Hertz-Mindlin+CDT, no cohesion", ["--threads", "1", "--bond-number", "0"] + HERTZ),
                  ("Hertz, no friction, no cohesion", ["--threads", "1", "--bond-number", "0", "--mu-r", "0",
                                                       "--mu-s", "0"] + HERTZ)]


def run_once(binary, folder, args):
    subprocess.run([binary, "--quiet", "--overwrite", "--out", folder] + args, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def run(binary, out, args, repeat, other=None):
    """Medians of `repeat` runs; with `other` (a second binary) the runs alternate and the result
    also holds the other's rates and the median pairwise ratio."""
    rates, others, last = [], [], None
    for k in range(repeat):
        last = run_once(binary, os.path.join(out, f"run{k}"), args)
        rates.append(last["particle_steps_per_second"])
        if other:
            others.append(run_once(other, os.path.join(out, f"other{k}"), args)["particle_steps_per_second"])
    result = {"median": statistics.median(rates), "min": min(rates), "max": max(rates), "summary": last}
    if other:
        result["other_median"] = statistics.median(others)
        result["ratio_to_other"] = statistics.median([a / b for a, b in zip(rates, others)])
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--heap", default="out/heap-paper/run.h5")
    parser.add_argument("--out", default="out/benchmarks")
    parser.add_argument("--only", choices=["heap", "hertz", "scaling"])
    parser.add_argument("--compare", help="a second build directory, run in turn with BUILD_DIR")
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    bench = os.path.join(args.build, "Drivers", "Benchmarks")
    other = os.path.join(args.compare, "Drivers", "Benchmarks", "HeapBenchmark") if args.compare else None
    rows = []
    groups = [("heap", HEAP_VARIANTS), ("hertz", HERTZ_VARIANTS)]
    for group, variants in groups:
        if args.only not in (None, group):
            continue
        heap = os.path.join(bench, "HeapBenchmark")
        reference = None
        for name, extra in variants:
            folder = os.path.join(args.out, group, name.replace(" ", "_").replace(",", "").replace("+", "_"))
            r = run(heap, folder, ["--heap", args.heap, "--steps", "1000"] + extra, args.repeat, other)
            s = r["summary"]
            reference = reference or r["median"]
            rows.append({"benchmark": "HeapBenchmark", "variant": name, "particles": s["particles"],
                         "median": r["median"], "min": r["min"], "max": r["max"],
                         "ratio_to_full": r["median"] / reference,
                         "memory_bytes_per_particle": s["memory_bytes_per_particle"],
                         "contacts_per_particle": s["contacts_per_particle"],
                         "other_median": r.get("other_median"), "ratio_to_other": r.get("ratio_to_other")})
    if args.only in (None, "scaling") and not args.compare:
        scaling = os.path.join(bench, "ScalingBenchmark")
        for n in (1000, 10000, 100000):
            steps = max(100, int(2e7 / n))
            r = run(scaling, os.path.join(args.out, "scaling", str(n)),
                    ["--particles", str(n), "--steps", str(steps), "--threads", "1", "--settle-time", "0.03"],
                    args.repeat)
            s = r["summary"]
            rows.append({"benchmark": "ScalingBenchmark", "variant": f"{n} particles, 1 thread",
                         "particles": s["particles"], "median": r["median"], "min": r["min"], "max": r["max"],
                         "memory_bytes_per_particle": s["memory_bytes_per_particle"],
                         "contacts_per_particle": s["contacts_per_particle"]})
    print(f"{'benchmark':17} {'variant':34} {'particles':>9} {'median p-steps/s':>17} {'min':>9} {'max':>9} "
          f"{'ratio':>6} {'B/particle':>10} {'contacts':>8}" + (f" {'other median':>12} {'this/other':>10}"
                                                              if args.compare else ""))
    for r in rows:
        line = (f"{r['benchmark']:17} {r['variant']:34} {r['particles']:9d} {r['median']:17.3e} {r['min']:9.2e} "
                f"{r['max']:9.2e} {r.get('ratio_to_full', float('nan')):6.2f} {r['memory_bytes_per_particle']:10.0f} "
                f"{r['contacts_per_particle']:8.2f}")
        if args.compare:
            line += f" {r['other_median']:12.3e} {r['ratio_to_other']:10.3f}"
        print(line)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "benchmarks.json"), "w") as f:
        json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
