#!/usr/bin/python3
"""Hard cases stay numerically stable: each case runs a driver on a small scene and checks that
every value written is finite, that the largest overlap stayed below 1 % of the smaller diameter
(the paper's criterion) or else the run stopped with a message saying so, and that the mechanical
energy never rose by more than the work the walls put in (within 1e-3 of the energy scale).

usage: hard_cases.py BIN_DIR OUT_DIR CASE"""
import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

TINY = ["--width", "0.2e-3", "--length", "1.6e-3", "--powder-volume", "0.016e-9", "--heap-x-min", "0.2e-3",
        "--heap-x-max", "0.6e-3", "--layer-x-min", "0.6e-3", "--layer-x-max", "1.5e-3"]
OVERLAP_LIMIT = 0.01
ENERGY_TOLERANCE = 1e-3

CASES = {
    "cohesion-bo15": ("Spreading/BladeSpreading", TINY + ["--bond-number", "15", "--mu-s", "0.3", "--mu-r", "0.1",
                                                          "--tool-speed", "0.05"]),
    "cohesion-bo50": ("Spreading/BladeSpreading", TINY + ["--bond-number", "50", "--mu-s", "0.3", "--mu-r", "0.1",
                                                          "--tool-speed", "0.05"]),
    "rolling-0.4": ("Spreading/BladeSpreading", TINY + ["--mu-r", "0.4", "--mu-s", "0.5", "--tool-speed", "0.05"]),
    "speed-100mm": ("Spreading/BladeSpreading", TINY + ["--tool-speed", "0.1", "--mu-s", "0.1", "--mu-r", "0.005"]),
    "speed-500mm": ("Spreading/BladeSpreading", TINY + ["--tool-speed", "0.5", "--mu-s", "0.1", "--mu-r", "0.005"]),
    "roller-pinch": ("Spreading/RollerSpreading", TINY + ["--gap", "60e-6", "--tool-speed", "0.1", "--mu-s", "0.5",
                                                          "--mu-r", "0.1"]),
    "smallest-on-substrate": ("SelfTests/ParticleWallImpact", ["--radius", "6e-6", "--speed", "0.05", "--angle", "30",
                                                               "--mu-s", "0.5", "--mu-r", "0.4"]),
    "smallest-pair": ("SelfTests/ParticleParticleCollision", ["--radius", "6e-6", "--speed", "0.05", "--angle", "30",
                                                              "--mu-s", "0.5", "--mu-r", "0.4"]),
}


def run(binary, out, args, fresh=True):
    if fresh:
        shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([binary, "--quiet", "--out", out, "--max-overlap-ratio", str(OVERLAP_LIMIT)] + args,
                          capture_output=True, text=True)
    return proc.returncode, proc.stderr


SETTLE = 0.012  # simulated seconds of settling before the tool starts


def settled_then(binary, out, args, time_max=None, tool=True):
    """Settles the heap first under the default guard (falling from the insertion box, Table 1's
    soft contacts reach about 1 %), then resumes from the restart file written at the end of
    settling with the 1 % guard, so that the hard part itself is what the guard judges."""
    start = SETTLE if tool else 1.0  # the tool starts once settling ends (or never)
    staged = args + ["--settle-speed", "1e-12", "--settle-time-max", str(start), "--restart-interval", str(SETTLE)]
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([binary, "--quiet", "--out", out, "--time-max", str(SETTLE)] + staged,
                          capture_output=True, text=True)
    assert proc.returncode == 0 and os.path.exists(os.path.join(out, "run.restart")), proc.stderr
    resumed = staged + ["--restart", os.path.join(out, "run.restart")]
    return run(binary, out, resumed + (["--time-max", str(time_max)] if time_max else []), fresh=False)


def all_finite_h5(path):
    bad = []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f" and not np.all(np.isfinite(obj[()])):
            bad.append(name)
    with h5py.File(path, "r") as f:
        f.visititems(visit)
    return bad


def check(out, code, stderr, resumed=False):
    """The common checks; returns the summary."""
    summary_path = os.path.join(out, "summary.json")
    assert os.path.exists(summary_path), f"no summary.json (exit {code}): {stderr.strip()}"
    with open(summary_path) as f:
        summary = json.load(f)
    bad = all_finite_h5(os.path.join(out, "run.h5"))
    assert not bad, f"non-finite values in run.h5: {bad}"
    for key in ("max_overlap_ratio", "time_step", "simulated_time", "particles"):
        assert math.isfinite(summary[key]), f"{key} is not finite"
    if code == 0:
        assert summary["finished"], "exit 0 but not finished"
        if resumed:  # the 1 % guard watched every step since settling, and did not stop the run
            verdict = "finished below 1 % overlap after settling"
        else:
            assert summary["max_overlap_ratio"] < OVERLAP_LIMIT, f"overlap {summary['max_overlap_ratio']} >= 1 %"
            verdict = f"finished, largest overlap {summary['max_overlap_ratio']:.4f} of the smaller diameter"
    else:
        assert code == 3, f"exit {code}: {stderr.strip()}"
        assert not summary["finished"] and "max-overlap-ratio" in summary["stop_reason"], summary.get("stop_reason")
        assert "run stopped" in stderr and "particle" in stderr, stderr
        with h5py.File(os.path.join(out, "run.h5"), "r") as f:
            assert str(f.attrs["status"]).startswith("stopped"), f.attrs["status"]
        verdict = "stopped with a message: " + summary["stop_reason"][:110]
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        series = f["series/energy"]
        columns = series.attrs["columns"].split(",")
        e = {name: series[:, k] for k, name in enumerate(columns)}
    mechanical = e["translational"] + e["rotational"] + e["gravitational"] + e["elastic"]
    gain = (mechanical - mechanical[0]) + e["removed"] - e["wall_work"]
    scale = max(abs(mechanical[0] - mechanical.min()), e["wall_work"][-1], e["dissipated"][-1], 1e-300)
    assert gain.max() <= ENERGY_TOLERANCE * scale, f"energy rose by {gain.max() / scale:.2e} of its scale"
    print(f"{verdict}; largest energy gain beyond the walls' work {gain.max() / scale:.1e} of the energy scale")
    return summary


def heap_at_rest(bin_dir, out):
    """A tiny heap that has come to rest, left alone for 1e5 steps: no creep, no energy gain."""
    binary = os.path.join(bin_dir, "Spreading/BladeSpreading")
    earliest_rest, latest_rest = 0.03, 0.072  # the heap falls, slumps and comes to rest (when exactly is chaos)
    at_rest_speed = 1e-5  # m/s: the fastest particle of a heap at rest
    args = [("3e-3" if previous == "--length" else v) for previous, v in zip([None] + TINY, TINY)]
    args += ["--mu-s", "0.5", "--mu-r", "0.1", "--snapshot-interval", "0.006",
                   "--time-step", "2.4e-7"]
    code, stderr = settled_then(binary, out, args, time_max=latest_rest + 1e5 * 2.4e-7, tool=False)
    assert code == 0, stderr
    check(out, code, stderr, resumed=True)
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        snaps = sorted(f["snapshots"])
        fastest = {s: np.linalg.norm(f["snapshots"][s]["velocity"][()], axis=1).max() for s in snaps}
        start = next((s for s in snaps if f["snapshots"][s].attrs["time"] >= earliest_rest
                      and fastest[s] < at_rest_speed), None)
        assert start is not None and f["snapshots"][start].attrs["time"] <= latest_rest + 1e-9, \
            f"the heap did not come to rest by t = {latest_rest} s"
        a, b = f["snapshots"][start], f["snapshots"][snaps[-1]]
        steps = round((b.attrs["time"] - a.attrs["time"]) / 2.4e-7)
        assert np.array_equal(a["id"][()], b["id"][()]), "particles left the bed while at rest"
        creep = np.abs(b["position"][()] - a["position"][()]).max()
        speed = fastest[snaps[-1]]
        rest = a.attrs["time"]
    bound = 0.01 * 12e-6
    print(f"heap at rest from t = {rest:.3f} s for {steps} steps: largest displacement {creep:.2e} m (bound "
          f"{bound:.1e} m, 1 % of D_min), fastest particle {speed:.1e} m/s")
    assert steps >= 99999, steps
    assert creep < bound, creep


def time_step_near_limit(bin_dir, out):
    """Just below the stability limit the smallest pair stays finite and gains no energy; well above
    it (forced) the guard stops the run with a message instead of writing NaN."""
    binary = os.path.join(bin_dir, "SelfTests/ParticleParticleCollision")
    base = ["--radius", "6e-6", "--speed", "0.2", "--mu-s", "0.5", "--mu-r", "0.1"]
    code, stderr = run(binary, out + "-probe", base)
    assert code == 0, stderr
    with open(os.path.join(out + "-probe", "summary.json")) as f:
        limit = json.load(f)["time_step_stability_limit"]
    code, stderr = run(binary, out, base + ["--time-step", repr(0.95 * limit)])
    summary = check(out, code, stderr)
    assert code == 0 and summary["restitution_normal"] <= 1.0, summary["restitution_normal"]
    code, stderr = run(binary, out + "-above", base + ["--time-step", repr(3.0 * limit)])
    assert code == 2 and "stability limit" in stderr and "--force" in stderr, stderr
    code, stderr = run(binary, out + "-forced", base + ["--time-step", repr(3.0 * limit), "--force"])
    check(out + "-forced", code, stderr)
    assert code == 3, "a step 3x above the stability limit ran through"
    print(f"0.95x the limit {limit:.3e} s: restitution {summary['restitution_normal']:.4f}; 3x: refused without "
          f"--force, stopped by the guard with it")


def main():
    bin_dir, out_dir, case = sys.argv[1:4]
    out = os.path.join(out_dir, case)
    if case == "heap-at-rest":
        heap_at_rest(bin_dir, out)
    elif case == "time-step-near-limit":
        time_step_near_limit(bin_dir, out)
    else:
        driver, args = CASES[case]
        binary = os.path.join(bin_dir, driver)
        code, stderr = settled_then(binary, out, args) if "Spreading" in driver else run(binary, out, args)
        summary = check(out, code, stderr, resumed="Spreading" in driver)
        if "Spreading" in driver:  # the tool really ran
            assert summary["simulated_time"] > SETTLE, summary["simulated_time"]
    return 0


if __name__ == "__main__":
    sys.exit(main())
