#!/usr/bin/python3
"""Runs the benchmarks several times and prints the medians of particle-steps per second, with
each variant's ratio to the full-physics heap (what each effect costs) and to one thread.

usage: run_benchmarks.py BUILD_DIR [--repeat N] [--heap FILE] [--out DIR] [--only heap|scaling]"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(binary, out, args, repeat):
    rates, last = [], None
    for k in range(repeat):
        folder = os.path.join(out, f"run{k}")
        subprocess.run([binary, "--quiet", "--overwrite", "--out", folder] + args, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(folder, "summary.json")) as f:
            last = json.load(f)
        rates.append(last["particle_steps_per_second"])
    return statistics.median(rates), min(rates), max(rates), last


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--heap", default="out/heap-paper/run.h5")
    parser.add_argument("--out", default="out/benchmarks")
    parser.add_argument("--only", choices=["heap", "scaling"])
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    bench = os.path.join(args.build, "Drivers", "Benchmarks")
    rows = []
    if args.only in (None, "heap"):
        heap = os.path.join(bench, "HeapBenchmark")
        variants = [("full physics, 1 thread", ["--threads", "1"]),
                    ("full physics, 2 threads", ["--threads", "2"]),
                    ("no adhesion", ["--threads", "1", "--bond-number", "0"]),
                    ("no adhesion, no rolling", ["--threads", "1", "--bond-number", "0", "--mu-r", "0"]),
                    ("no friction, no adhesion", ["--threads", "1", "--bond-number", "0", "--mu-r", "0",
                                                  "--mu-s", "0"])]
        reference = None
        for name, extra in variants:
            median, low, high, s = run(heap, os.path.join(args.out, "heap", name.replace(" ", "_").replace(",", "")),
                                       ["--heap", args.heap, "--steps", "1000"] + extra, args.repeat)
            reference = reference or median
            rows.append({"benchmark": "HeapBenchmark", "variant": name, "particles": s["particles"],
                         "median": median, "min": low, "max": high, "ratio_to_full": median / reference,
                         "memory_bytes_per_particle": s["memory_bytes_per_particle"],
                         "contacts_per_particle": s["contacts_per_particle"]})
    if args.only in (None, "scaling"):
        scaling = os.path.join(bench, "ScalingBenchmark")
        for n in (1000, 10000, 100000):
            steps = max(100, int(2e7 / n))
            median, low, high, s = run(scaling, os.path.join(args.out, "scaling", str(n)),
                                       ["--particles", str(n), "--steps", str(steps), "--threads", "1",
                                        "--settle-time", "0.03"], args.repeat)
            rows.append({"benchmark": "ScalingBenchmark", "variant": f"{n} particles, 1 thread",
                         "particles": s["particles"], "median": median, "min": low, "max": high,
                         "memory_bytes_per_particle": s["memory_bytes_per_particle"],
                         "contacts_per_particle": s["contacts_per_particle"]})
    print(f"{'benchmark':17} {'variant':28} {'particles':>9} {'median p-steps/s':>17} {'min':>9} {'max':>9} "
          f"{'ratio':>6} {'B/particle':>10} {'contacts':>8}")
    for r in rows:
        print(f"{r['benchmark']:17} {r['variant']:28} {r['particles']:9d} {r['median']:17.3e} {r['min']:9.2e} "
              f"{r['max']:9.2e} {r.get('ratio_to_full', float('nan')):6.2f} {r['memory_bytes_per_particle']:10.0f} "
              f"{r['contacts_per_particle']:8.2f}")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "benchmarks.json"), "w") as f:
        json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
