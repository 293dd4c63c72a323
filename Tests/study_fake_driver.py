#!/usr/bin/python3
"""A stand-in driver for the Study tool's tests (fast, and with restart support before the real
drivers have it). `--help` looks like a Boost driver's; a run takes --steps steps of --step-seconds,
writes run.restart after every step (unless FAKE_NO_RESTART is set: then --restart is not offered)
and finally summary.json, whose results depend on the options only. --fail N exits with code N
after writing to stderr; --set-cv -1 leaves cv out of the summary; --noise S adds a normal deviate
of standard deviation S to mass_fraction, drawn from the seed and the other options (so each
seed is another sample, and a rerun gives the same value). Like the real drivers, it refuses
(exit 2, naming the option) a value that is not a number or out of range (mu-s and mu-r in [0, 10],
time-max > 0), an --out folder holding an earlier run unless --overwrite or --restart, and with
--check only validates the options and exits (0 or 2) writing nothing. FAKE_LOG: a file that gets
each argv (--check calls included); FAKE_STEP_SECONDS: overrides --step-seconds (a rerun that is
quicker but has the same options)."""
import json
import os
import random
import sys
import time

RESTART = not os.environ.get("FAKE_NO_RESTART")
OPTIONS = {"mu-s": 0.5, "mu-r": 0.1, "tool-speed": 0.1, "bond-number": 0.0, "steps": 5, "step-seconds": 0.05,
           "fail": 0, "set-cv": 0.0, "seed": 1, "time-max": 1.0, "noise": 0.0}
RANGES = {"mu-s": (0.0, 10.0), "mu-r": (0.0, 10.0), "time-max": (1e-300, float("inf"))}
RUN_FILES = ("summary.json", "run.restart")


def usage():
    lines = ["Fake options (SI units):", "  -h [ --help ]                 print this help and exit",
             "  --out arg (=out/Fake)         output folder", "  --quiet                       no progress line",
             "  --force                       run anyway",
             "  --overwrite                   replace the earlier run in --out",
             "  --check                       check the options and exit: 0 valid, 2 refused"]
    lines += [f"  --{k} arg (={v})              option {k}" for k, v in OPTIONS.items()]
    lines += ["                                (a continuation line naming --not-an-option)"]
    if RESTART:
        lines.append("  --restart arg                 resume from this restart file")
    print("\n".join(lines))


def main(argv):
    if os.environ.get("FAKE_LOG"):
        with open(os.environ["FAKE_LOG"], "a") as f:
            f.write(json.dumps(argv) + "\n")
    if "--help" in argv:
        usage()
        return 0
    values, out, restart, i = dict(OPTIONS), "out/Fake", None, 0
    switches = set()
    while i < len(argv):
        key = argv[i][2:]
        if key in ("quiet", "force", "overwrite", "check"):
            switches.add(key)
            i += 1
            continue
        if i + 1 >= len(argv):
            print(f"Fake: error: option --{key} needs a value", file=sys.stderr)
            return 2
        if key == "out":
            out = argv[i + 1]
        elif key == "restart" and RESTART:
            restart = argv[i + 1]
        elif key in OPTIONS:
            try:
                values[key] = type(OPTIONS[key])(float(argv[i + 1]))
            except ValueError:
                print(f"Fake: error: option --{key}: '{argv[i + 1]}' is not a number", file=sys.stderr)
                return 2
            lo, hi = RANGES.get(key, (-float("inf"), float("inf")))
            if not lo <= values[key] <= hi:
                print(f"Fake: error: option --{key}: {argv[i + 1]} is out of range; allowed: {lo:g} <= {key} <= {hi:g}",
                      file=sys.stderr)
                return 2
        else:
            print(f"Fake: error: unknown option --{key}", file=sys.stderr)
            return 2
        i += 2
    if "check" in switches:
        if "quiet" not in switches:
            print("Fake: the options are valid")
        return 0
    earlier = [name for name in RUN_FILES if os.path.exists(os.path.join(out, name))]
    if earlier and not restart and "overwrite" not in switches:
        print(f"Fake: error: option --out: '{out}' holds an earlier run ({', '.join(earlier)}); give --overwrite "
              "to replace it, or --restart to resume it", file=sys.stderr)
        return 2
    for name in earlier if not restart else []:
        os.remove(os.path.join(out, name))
    os.makedirs(out, exist_ok=True)
    start, step = time.monotonic(), 0
    if restart:
        with open(restart) as f:
            step = json.load(f)["step"]
    first = step
    while step < values["steps"]:
        time.sleep(float(os.environ.get("FAKE_STEP_SECONDS", values["step-seconds"])))
        step += 1
        if RESTART:
            with open(os.path.join(out, "run.restart.tmp"), "w") as f:
                json.dump({"step": step}, f)
            os.replace(os.path.join(out, "run.restart.tmp"), os.path.join(out, "run.restart"))
    if values["fail"]:
        print("Fake: step 3: something went wrong", file=sys.stderr)
        print(f"Fake: error: failing on purpose with code {values['fail']}", file=sys.stderr)
        return values["fail"]
    mf = 0.6 / (1.0 + 4.0 * values["mu-s"] + 2.0 * values["mu-r"] + 0.02 * values["bond-number"])
    if values["noise"]:
        sample = json.dumps({k: v for k, v in sorted(values.items()) if k not in ("steps", "step-seconds")})
        mf += random.Random(sample).gauss(0.0, values["noise"])
    summary = {"driver": "Fake", "parameters": dict(values, out=out), "mass_fraction": mf,
               "retained_fraction_by_class": [0.9, 0.8 - values["mu-s"], 0.5],
               "size_class_edges": [1.2e-05, 3e-05, 5e-05, 7.9e-05], "wall_seconds": time.monotonic() - start,
               "steps_here": values["steps"] - first, "energy": {"dissipated": 1e-9},
               "energy_balance_error": 1e-6 * values["mu-s"]}
    if values["set-cv"] >= 0:
        summary["cv"] = values["set-cv"] or ((100 * mf / 20.0) ** 0.5 + (100 * mf / 20.5) ** 3.0) ** -1
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
