#!/usr/bin/python3
"""MultiLayerSpreading end to end.

first-layer: the first layer of a multi-layer run equals a single spread (BladeSpreading or
  RollerSpreading) with the same options and seed, to the bit: MF, cv and the phi_bar map, every
  snapshot up to the end of that layer, and the particles' state when it came to rest. Later layers
  report their own MF (the newly retained mass), and the bed's MF is the mean of the layers'.
restart: a run killed with SIGKILL after its first restart file written once layer 1 was at rest,
  resumed with 2 threads, ends bit-identical (summary, every layer's record, map and particles) to
  the run never stopped with 1 thread; the resumed run does not spread layer 1 again.

usage: multilayer_test.py first-layer SINGLE MULTI_OUT OUT [options...]
       multilayer_test.py restart MULTI SINGLE OUT [options...]
(options: the driver options both runs share; the multi-layer run's own are taken from MULTI_OUT's
summary.json, or given after the shared options in restart mode.)"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

PARTICLE_FIELDS = ("position", "velocity", "angular_velocity", "radius")
MULTI_ONLY = {"tool", "layers", "dose-volume", "return-speed", "lift-height"}


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def by_id(group):
    order = np.argsort(group["id"][()])
    return {name: group[name][()][order] for name in PARTICLE_FIELDS}


def compare_first_layer(single_out, multi_out):
    single = json.load(open(os.path.join(single_out, "summary.json")))
    multi = json.load(open(os.path.join(multi_out, "summary.json")))
    layers = multi["layers"]
    for key in ("mass_fraction", "cv", "phi_bar_mean", "phi_bar_std"):
        if layers[key][0] != single[key]:
            fail(f"layer 1 {key} {layers[key][0]!r} differs from the single spread's {single[key]!r}")
    if layers["slab_mass_fraction"][0] != single["mass_fraction"]:
        fail("layer 1's slab MF differs from the single spread's MF")
    for key, single_key in (("settle_end_time", "settle_end_time"), ("relax_end_time", "relax_end_time")):
        if layers[key][0] != single[single_key]:
            fail(f"layer 1 {key} differs: {layers[key][0]!r} vs {single[single_key]!r}")
    with h5py.File(os.path.join(single_out, "run.h5"), "r") as a, h5py.File(os.path.join(multi_out, "run.h5"), "r") as b:
        layer1 = b["layers/layer_1"]
        end = layer1.attrs["time"]
        snaps_a, snaps_b = sorted(a["snapshots"]), sorted(b["snapshots"])
        last = a["snapshots"][snaps_a[-1]]
        if last.attrs["time"] != end:
            fail(f"the single spread ended at {last.attrs['time']!r} s, layer 1 at {end!r} s")
        x, y = by_id(last), by_id(layer1["particles"])
        for name in PARTICLE_FIELDS:
            if x[name].shape != y[name].shape or not np.array_equal(x[name], y[name]):
                fail(f"layer 1's particle {name} at rest differs from the single spread's final state")
        if not np.array_equal(a["layer/phi_bar"][()], layer1["phi_bar"][()]):
            fail("layer 1's phi_bar map differs from the single spread's")
        compared = 0
        for name in snaps_a[:-1]:  # every periodic snapshot of the single spread, at the same index
            sa, sb = a["snapshots"][name], b["snapshots"][name]
            if sa.attrs["time"] != sb.attrs["time"]:
                fail(f"snapshot {name} at {sa.attrs['time']!r} s vs {sb.attrs['time']!r} s")
            for field in ("position", "velocity", "angular_velocity", "id"):
                if not np.array_equal(sa[field][()], sb[field][()]):
                    fail(f"snapshot {name} ({sa.attrs['time']} s): {field} differs")
            compared += 1
        if len(snaps_b) <= len(snaps_a):
            fail("the multi-layer run has no snapshot after its first layer")
        # later layers: their own MF, and the bed's the mean of the layers'
        n = len(layers["layer"])
        if n < 2 or min(layers["completed"]) != 1:
            fail(f"expected at least 2 completed layers, got {layers['layer']} {layers['completed']}")
        gap = multi["parameters"]["gap"]
        for k in range(1, n):
            if layers["new_mass"][k] != layers["bed_mass"][k] - layers["bed_mass"][k - 1]:
                fail(f"layer {k + 1}: new_mass is not the bed's growth")
            if not layers["mass_fraction"][k] > 0 or layers["mass_fraction"][k] == layers["mass_fraction"][0]:
                fail(f"layer {k + 1}: MF {layers['mass_fraction'][k]} is not its own")
            if layers["dosed_particles"][k] <= 0 or layers["return_touch_checks"][k] != 0:
                fail(f"layer {k + 1}: dose {layers['dosed_particles'][k]}, "
                     f"tool touched the bed on its way back at {layers['return_touch_checks'][k]} checks")
            tool = b[f"layers/layer_{k + 1}/tool"].attrs
            bottom = tool["z_bottom"] if "z_bottom" in tool else tool["axis_z"] - tool["radius"]
            if not abs(bottom - (k + 1) * gap) < 1e-12:
                fail(f"layer {k + 1}: the tool spread at {bottom} m, not {(k + 1) * gap} m")
        mean = float(np.mean(layers["mass_fraction"]))
        if not abs(multi["bed"]["mass_fraction"] - mean) <= 1e-12 * mean:
            fail(f"bed MF {multi['bed']['mass_fraction']} is not the mean of the layers' {mean}")
    print(f"layer 1 equals the single spread to the bit (MF {single['mass_fraction']:.6g}, cv {single['cv']:.6g}, "
          f"{compared} snapshots and the state at rest, {len(x['radius'])} particles); later layers' MF: "
          f"{layers['mass_fraction'][1:]}")


def run(cmd, **kwargs):
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, universal_newlines=True, **kwargs).stdout


def shared_options(options):
    """The options without the multi-layer driver's own (--name value pairs)."""
    out, i = [], 0
    while i < len(options):
        name = options[i].lstrip("-")
        if name in MULTI_ONLY:
            i += 2
            continue
        out.append(options[i])
        i += 1
    return out


def first_layer(single, multi_out, out, options):
    params = json.load(open(os.path.join(multi_out, "summary.json")))["parameters"]
    single_out = os.path.join(out, "single")
    run([single, "--quiet", "--overwrite", "--threads", str(params["threads"]), "--seed", str(params["seed"]),
         "--out", single_out] + shared_options(options))
    compare_first_layer(single_out, multi_out)


def layer_one_in_checkpoint(folder):
    try:
        with h5py.File(os.path.join(folder, "run.h5"), "r") as f:
            return "layers/layer_1" in f
    except (OSError, KeyError):
        return False


def restart(multi, single, out, options):
    shutil.rmtree(out, ignore_errors=True)  # no earlier run.h5 for the poll below to see
    os.makedirs(out)
    common = ["--quiet", "--restart-interval", "0.004"] + options
    straight, killed = os.path.join(out, "straight"), os.path.join(out, "killed")
    started = time.time()
    run([multi, "--threads", "1", "--out", straight] + common)
    # layer 1 comes before the end of the straight run; on a loaded machine a run on 2 threads can
    # be many times slower than one on 1 thread (each step waits for the thread descheduled last),
    # so this guard against a hang is generous
    wait = 300.0 + 6.0 * (time.time() - started)
    proc = subprocess.Popen([multi, "--threads", "2", "--out", killed] + common, stdout=subprocess.DEVNULL)
    deadline = time.time() + wait
    while not layer_one_in_checkpoint(killed):
        if proc.poll() is not None:
            fail("the run finished before it could be killed after layer 1: make the scene longer")
        if time.time() > deadline:
            proc.kill()
            fail(f"no checkpoint after layer 1 within {wait:.0f} s")
        time.sleep(0.2)
    restart_file = os.path.join(killed, "run.restart")
    while not (os.path.exists(restart_file) and
               os.path.getmtime(restart_file) >= os.path.getmtime(os.path.join(killed, "run.h5"))):
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if os.path.exists(os.path.join(killed, "summary.json")):
        fail("the killed run has a summary: it was not killed mid-run")
    resumed = run([multi, "--threads", "2", "--out", killed, "--restart", restart_file] +
                  common)
    if "layer 1 of" in resumed or "layer 2 of" not in resumed:
        fail("the resumed run did not start between layers 1 and 2:\n" + resumed)
    compare = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compare_summary.py")
    run(["/usr/bin/python3", compare, "--rtol", "0", "--atol", "0", os.path.join(straight, "summary.json"),
         os.path.join(killed, "summary.json")])
    with h5py.File(os.path.join(straight, "run.h5"), "r") as a, h5py.File(os.path.join(killed, "run.h5"), "r") as b:
        if sorted(a["layers"]) != sorted(b["layers"]):
            fail(f"layer groups differ: {sorted(a['layers'])} vs {sorted(b['layers'])}")
        for name in sorted(a["layers"]):
            ga, gb = a["layers"][name], b["layers"][name]
            if dict(ga.attrs) != dict(gb.attrs) or not np.array_equal(ga["phi_bar"][()], gb["phi_bar"][()]):
                fail(f"{name}: record or map differs after the restart")
            for field in PARTICLE_FIELDS + ("id",):
                if not np.array_equal(ga["particles"][field][()], gb["particles"][field][()]):
                    fail(f"{name}: particle {field} differs after the restart")
        sa, sb = sorted(a["snapshots"]), sorted(b["snapshots"])
        if sa != sb:
            fail(f"snapshots differ: {len(sa)} vs {len(sb)}")
        if not np.array_equal(a["series/energy"][()], b["series/energy"][()]):
            fail("energy series differ after the restart")
        layers = len(a["layers"])
    print(f"killed after layer 1, resumed with 2 threads: bit-identical to the straight 1-thread run "
          f"({len(sa)} snapshots, {layers} layers)")
    first_layer(single, straight, out, options)


def main():
    if len(sys.argv) < 5 or sys.argv[1] not in ("first-layer", "restart"):
        print(__doc__)
        return 2
    if sys.argv[1] == "first-layer":
        first_layer(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:])
    else:
        restart(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
