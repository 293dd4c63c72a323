#!/usr/bin/python3
"""Drivers/Benchmarks/AccuracyCost.py on the tiny scene (about 20 s): the time-step sweep with two
ratios (t_c/10 and t_c/20) and one other seed; summary.json's structure, both runs finished, every
value finite, and what must hold physically: the finer step has the same t_c and half the step, and
a smaller energy balance residual (the scheme's error is second order: measured 1.6e-4 at t_c/10
and 3.9e-5 at t_c/20). The largest overlap is printed, not asserted: it is set by the load on the
particles wedged under the blade, not by the integration error, and chaos decides which particle
is wedged (tiny scene: 0.053 at t_c/10, 0.060 at t_c/20). Bad input exits 2 naming the option.
usage: accuracy_cost_test.py ACCURACY_COST_PY BLADE_SPREADING SCRATCH_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def finite_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def all_finite(x, path="summary"):
    """Paths of the numbers in x that are not finite (null is allowed only for stop_reason etc.)."""
    bad = []
    if isinstance(x, dict):
        for k, v in x.items():
            bad += all_finite(v, f"{path}.{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            bad += all_finite(v, f"{path}[{i}]")
    elif isinstance(x, float) and not math.isfinite(x):
        bad.append(path)
    return bad


def run(script, *args):
    done = subprocess.run([script, *args], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def main():
    script, driver, scratch = sys.argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    out = os.path.join(scratch, "time-step")

    # Bad input: exit 2, the option named, nothing run.
    for args, option in [(["--scene", "huge"], "--scene"), (["--threads", "0"], "--threads"),
                         (["--ratios", "0.1,abc"], "--ratios"), (["--sweep", "fast"], "--sweep"),
                         (["--", "--time-step-ratio", "0.1"], "--time-step-ratio"),
                         (["--scene", "tiny", "--driver", driver, "--out", os.path.join(scratch, "bad"), "--",
                           "--mu-s", "-1"], "--mu-s")]:
        code, _, err = run(script, *args)
        check(code == 2 and option in err, f"{' '.join(args[-2:])}: exit 2 naming {option} (got {code}: {err.strip()[-120:]})")
    check(not os.path.exists(os.path.join(scratch, "bad")), "no output folder left behind after the driver refused its options")

    code, stdout, stderr = run(script, "--scene", "tiny", "--sweep", "time-step", "--ratios", "0.1,0.05", "--seeds", "2",
                               "--threads", "1", "--driver", driver, "--out", out, "--quiet")
    print(stdout + stderr)
    check(code == 0, f"the sweep exits 0 (got {code})")
    try:
        summary = json.load(open(os.path.join(out, "summary.json")))
    except (OSError, ValueError) as e:
        check(False, f"summary.json readable ({e})")
        return 1
    for key in ("driver", "scene", "threads", "particle_steps_per_second", "rows", "seed_spread", "seed_runs"):
        check(key in summary, f"summary.json has {key}")
    check(summary.get("driver") == "AccuracyCost" and summary.get("scene") == "tiny" and summary.get("threads") == 1,
          "driver AccuracyCost, scene tiny, threads 1")
    check(all_finite(summary) == [], f"no non-finite number in summary.json ({all_finite(summary)[:3]})")
    rows = {r["options"]["time-step-ratio"]: r for r in summary.get("rows", [])}
    check(sorted(rows) == [0.05, 0.1], f"one row per ratio (got {sorted(rows)})")
    if sorted(rows) != [0.05, 0.1]:
        return 1
    coarse, fine = rows[0.1], rows[0.05]
    numbers = ["wall_seconds", "cpu_seconds", "particle_steps_per_second", "particle_steps_per_cpu_second", "steps",
               "time_step", "mass_fraction", "cv", "phi_bar_mean", "max_overlap_ratio", "energy_balance_error",
               "neighbour_list_builds"]
    for name, r in (("t_c/10", coarse), ("t_c/20", fine)):
        check(r.get("finished") is True and r.get("exit_code") == 0, f"{name}: the run finished")
        check(all(finite_number(r.get(k)) for k in numbers), f"{name}: every reported value is a finite number")
        check(os.path.isfile(os.path.join(out, r["run"], "summary.json")), f"{name}: its run is in {r['run']}")
        check(r["wall_seconds"] > 0 and r["particle_steps_per_second"] > 0 and r["cpu_seconds"] > 0, f"{name}: positive timings")
        check(0 <= r["max_overlap_ratio"] < 0.2, f"{name}: largest overlap {r['max_overlap_ratio']:.4f} below the guard 0.2")
    check(fine["reference"] and not coarse["reference"], "the driver default t_c/20 is the reference")
    check(summary["particle_steps_per_second"] == fine["particle_steps_per_second"],
          "particle_steps_per_second is the reference's")
    check(abs(coarse["time_step"] / fine["time_step"] - 2.0) < 1e-12 and
          abs(coarse["collision_time_shortest"] / fine["collision_time_shortest"] - 1.0) < 1e-12,
          "the same t_c, the step halved")
    check(abs(fine["time_step_over_collision_time"] - 0.05) < 1e-12, "dt / t_c = 0.05 for the reference")
    ec, ef = abs(coarse["energy_balance_error"]), abs(fine["energy_balance_error"])
    check(ef < ec, f"the finer step closes the energy balance better: |residual| {ef:.3g} at t_c/20 < {ec:.3g} at t_c/10")
    print(f"note largest overlap {coarse['max_overlap_ratio']:.4f} at t_c/10, {fine['max_overlap_ratio']:.4f} at t_c/20 (not asserted)")
    spread = summary["seed_spread"]
    check(spread and spread.get("seeds") == [1, 2] and len(summary["seed_runs"]) == 2 and
          all(r.get("finished") for r in summary["seed_runs"]), "the reference was also run with seed 2, and finished")
    check(spread and all(finite_number(spread[k]["range"]) and spread[k]["range"] >= 0 for k in ("mass_fraction", "cv")),
          "seed-to-seed range of MF and cv reported")
    check("seed-to-seed spread" in stdout and "time-step-ratio=0.1" in stdout and "energy resid." in stdout,
          "the table is printed with the spread")
    check(os.path.isfile(os.path.join(out, "table.txt")) and os.path.isfile(os.path.join(out, "table.md")),
          "table.txt and table.md written")
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
