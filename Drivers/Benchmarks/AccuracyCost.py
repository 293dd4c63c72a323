#!/usr/bin/python3
"""AccuracyCost: what accuracy costs in time (issue 5, item 3).

Runs the blade-spreading scene (BladeSpreading, fixed seed) once per setting of one numerical
parameter and reports, per setting, the cost (wall time, CPU time, particle-steps per second) and
the accuracy (MF, cv, phi_bar mean, the largest overlap, the energy balance residual):

  --sweep time-step  --time-step-ratio 0.1, 0.05, 0.02, 0.01, 0.005 (t_c/10 .. t_c/200; t_c is the
                     collision time of the pair of the smallest particles; the driver default 0.05
                     is the reference)
  --sweep skin       --skin-ratio 0.1, 0.3, 0.6, 1.0 (of the smallest diameter; reference 0.3)
  --sweep cg         --cg-grid 50, 100, 200 at --cg-width 40e-6 and --cg-width 20e-6, 40e-6, 80e-6
                     at --cg-grid 100 (reference 100 and 40e-6). The driver cannot re-analyse a
                     finished run, so each CG setting is a full run at the default time step; the
                     dynamics are identical (same seed, same options), so MF is identical and only
                     the analysis differs: the script checks that and says so.
  --sweep all        the three; a run whose options equal another's (the three references) is run
                     once and shared.

Granular flows are chaotic: any change of a numerical setting (even one that should not matter)
gives another trajectory. The reference setting is therefore also run with other seeds (--seeds,
default 2,3), and the seed-to-seed range of MF and cv is printed next to each table; a difference
from the reference larger than that range is marked '*' (beyond chaos, as far as three seeds tell).

Writes DIR/summary.json (driver "AccuracyCost", scene, threads, particle_steps_per_second of the
reference, rows: one per setting, seed_runs and seed_spread, machine), DIR/table.txt and
DIR/table.md (the printed tables, plain and Markdown), and every run into DIR/runs/<setting>/.
The driver binary is copied into DIR/driver/ first, so that a rebuild during a long sweep does not
mix two builds; its sha256 is in summary.json.

CPU seconds (user + system of the driver process) are measured besides the driver's wall_seconds
(time loop only): with --threads 1 they equal the wall time on an idle machine, and unlike it they
stay meaningful when other jobs share the cores.

Exit codes: 0 every run finished; 1 some run stopped or failed (summary.json is still written,
with "finished": false in its row); 2 bad input (a message names the option; also when the driver
refuses the options passed through after --).

Example:
  Drivers/Benchmarks/AccuracyCost.py --out out/accuracy/time-step --sweep time-step --threads 1
  Drivers/Benchmarks/AccuracyCost.py --scene tiny --sweep skin --out out/acc -- --mu-s 0.1
"""
import argparse
import hashlib
import json
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time

from accuracy_tables import COLUMNS, SPREAD_KEYS, fmt, markdown_table, plain_table, spread_text, table_rows

NAME = "AccuracyCost"
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_DRIVER = os.path.join(REPO, "build", "Drivers", "Spreading", "BladeSpreading")

# The spreading drivers' defaults of the swept options (every run passes all four explicitly, so
# that runs of different sweeps with the same physics have the same command line).
DEFAULTS = {"--time-step-ratio": 0.05, "--skin-ratio": 0.3, "--cg-grid": 100, "--cg-width": 40e-6}

SCENES = {
    "small": [("--preset", "small")],
    "tiny": [("--width", "0.2e-3"), ("--length", "1.6e-3"), ("--powder-volume", "0.016e-9"),
             ("--heap-x-min", "0.2e-3"), ("--heap-x-max", "0.6e-3"), ("--layer-x-min", "0.6e-3"),
             ("--layer-x-max", "1.5e-3"), ("--tool-speed", "0.1")],
}

TIME_STEP_RATIOS = [0.1, 0.05, 0.02, 0.01, 0.005]
SKIN_RATIOS = [0.1, 0.3, 0.6, 1.0]
CG_GRIDS = [50, 100, 200]
CG_WIDTHS = [20e-6, 40e-6, 80e-6]

# Options the script sets itself; the ones a sweep varies are refused after -- for that sweep.
ALWAYS_SET = ["--out", "--threads", "--seed", "--quiet", "--restart", "--help", "-h"]
SWEPT = {"time-step": ["--time-step-ratio", "--time-step"], "skin": ["--skin-ratio"],
         "cg": ["--cg-grid", "--cg-width"]}
DRIVER_FLAGS = {"--force", "--quiet", "--help", "-h"}  # driver options without a value


class BadInput(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# command line

def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer")
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is out of range; allowed: >= 1")
    return value


def ratio_list(text):
    values = []
    for item in text.split(","):
        try:
            value = float(item)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{item!r} is not a number; give ratios separated by commas, e.g. 0.1,0.05")
        if not (math.isfinite(value) and 0.0 < value <= 1.0):
            raise argparse.ArgumentTypeError(f"{item} is out of range; allowed: 0 < ratio <= 1")
        values.append(value)
    if len(values) < 1 or len(set(values)) != len(values):
        raise argparse.ArgumentTypeError("give at least one ratio, each once")
    return values


def seed_list(text):
    if text.strip().lower() == "none":
        return []
    seeds = []
    for item in text.split(","):
        try:
            seed = int(item)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{item!r} is not an integer; give seeds like 2,3 or 'none'")
        if seed < 0:
            raise argparse.ArgumentTypeError(f"{seed} is out of range; allowed: seed >= 0")
        seeds.append(seed)
    if len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError("each seed once")
    return seeds


def parse_command_line(argv):
    if "--" in argv:
        split = argv.index("--")
        own, passthrough = argv[:split], argv[split + 1:]
    else:
        own, passthrough = argv, []
    parser = argparse.ArgumentParser(
        prog=NAME, formatter_class=argparse.RawDescriptionHelpFormatter,
        usage="%(prog)s [options] [-- driver options...]",
        description="Cost and accuracy of the time step, the neighbour-list skin and the coarse-graining "
                    "grid and width on the blade-spreading scene (BladeSpreading, fixed seed).",
        epilog="Options after -- go to BladeSpreading unchanged (e.g. -- --mu-s 0.1); they win over the "
               "scene's, but may not set an option the sweep varies, nor --out, --threads, --seed.\n"
               "Exit codes: 0 all runs finished, 1 some run stopped or failed, 2 bad input.")
    parser.add_argument("--out", default=os.path.join("out", NAME), metavar="DIR",
                        help="output folder: summary.json, table.txt, table.md, runs/<setting>/ (default: out/AccuracyCost)")
    parser.add_argument("--threads", type=positive_int, default=1, metavar="N",
                        help="threads of every run (default 1; results do not depend on it, the cost does)")
    parser.add_argument("--scene", choices=["small", "tiny"], default="small",
                        help="small: the default small preset of BladeSpreading (about 1430 particles); "
                             "tiny: the tests' 0.2 x 1.6 mm bed (about 400 particles). Default small")
    parser.add_argument("--sweep", choices=["time-step", "skin", "cg", "all"], default="time-step",
                        help="what to vary (default time-step)")
    parser.add_argument("--seeds", type=seed_list, default=[2, 3], metavar="LIST",
                        help="other seeds run at the reference setting for the seed-to-seed spread "
                             "(default 2,3; 'none' for none; the sweep itself uses seed 1)")
    parser.add_argument("--driver", default=DEFAULT_DRIVER, metavar="PATH",
                        help="the BladeSpreading binary (default: build/Drivers/Spreading/BladeSpreading of this checkout)")
    parser.add_argument("--reuse", action="store_true",
                        help="keep a run of DIR/runs/ already done with the same driver and options (to resume "
                             "an interrupted sweep; its timings are those of the earlier run)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    # advanced (hidden): other time-step ratios, e.g. two for a quick test
    parser.add_argument("--ratios", type=ratio_list, default=TIME_STEP_RATIOS, help=argparse.SUPPRESS)
    args = parser.parse_args(own)
    if args.ratios != TIME_STEP_RATIOS and args.sweep not in ("time-step", "all"):
        parser.error("argument --ratios: only with --sweep time-step or all")
    try:
        args.passthrough = parse_passthrough(passthrough, args.sweep)
    except BadInput as e:
        parser.error(str(e))
    driver = os.path.abspath(args.driver)
    if not (os.path.isfile(driver) and os.access(driver, os.X_OK)):
        parser.error(f"argument --driver: {args.driver} is not an executable file (build the drivers: "
                     f"cmake --build build)")
    args.driver = driver
    return args


def parse_passthrough(tokens, sweep):
    """The options after -- as (name, value or None) pairs, in order."""
    pairs, i = [], 0
    refused = ALWAYS_SET + sum((SWEPT[s] for s in SWEPT if sweep in (s, "all")), [])
    while i < len(tokens):
        token = tokens[i]
        if not token.startswith("-") or token == "-":
            raise BadInput(f"driver options after --: {token!r} is not an option (expected --name [value])")
        name, value = token, None
        if "=" in token:
            name, value = token.split("=", 1)
        elif name not in DRIVER_FLAGS and i + 1 < len(tokens) and not tokens[i + 1].startswith("--"):
            value = tokens[i + 1]
            i += 1
        if name in refused:
            raise BadInput(f"driver option {name} after --: set by {NAME} itself"
                           + (f" (the {sweep} sweep varies it)" if name not in ALWAYS_SET else "")
                           + "; allowed after --: any other BladeSpreading option")
        pairs.append((name, value))
        i += 1
    return pairs


# ----------------------------------------------------------------------------------------------
# settings

class Setting:
    def __init__(self, sweep, name, options, reference):
        self.sweep, self.name, self.options, self.reference = sweep, name, options, reference


def settings_of(sweep, ratios):
    if sweep == "time-step":
        reference = DEFAULTS["--time-step-ratio"] if DEFAULTS["--time-step-ratio"] in ratios else ratios[0]
        return [Setting(sweep, f"time-step-ratio={fmt(r)}", {"--time-step-ratio": r}, r == reference) for r in ratios]
    if sweep == "skin":
        return [Setting(sweep, f"skin-ratio={fmt(s)}", {"--skin-ratio": s}, s == DEFAULTS["--skin-ratio"])
                for s in SKIN_RATIOS]
    if sweep == "cg":
        out = []
        for g in CG_GRIDS:
            out.append(Setting(sweep, f"cg-grid={g} cg-width={fmt(DEFAULTS['--cg-width'])}",
                               {"--cg-grid": g, "--cg-width": DEFAULTS["--cg-width"]}, g == DEFAULTS["--cg-grid"]))
        for w in CG_WIDTHS:
            if w != DEFAULTS["--cg-width"]:
                out.append(Setting(sweep, f"cg-grid={DEFAULTS['--cg-grid']} cg-width={fmt(w)}",
                                   {"--cg-grid": DEFAULTS["--cg-grid"], "--cg-width": w}, False))
        return out
    raise ValueError(sweep)


def driver_arguments(scene, passthrough, swept, threads, seed):
    """The driver's command line (without --out): scene, then the passed-through options (which win
    over the scene's), then all four swept options (default or the setting's), threads and seed."""
    options = dict(SCENES[scene])
    for name, value in passthrough:
        options[name] = value
    for name, default in DEFAULTS.items():
        if name not in options:
            options[name] = fmt(swept.get(name, default))
    argv = []
    for name, value in options.items():
        argv.append(name)
        if value is not None:
            argv.append(str(value))
    return argv + ["--threads", str(threads), "--seed", str(seed), "--quiet"]


def directory_name(setting_name, seed):
    name = setting_name.replace("=", "-").replace(" ", "_")
    return name if seed == 1 else f"{name}_seed-{seed}"


# ----------------------------------------------------------------------------------------------
# running

def sha256_of(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def children_cpu_seconds():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def run_driver(driver, sha, run_dir, argv, reuse):
    """Runs the driver once into run_dir; returns (summary or None, info)."""
    stamp_path = os.path.join(run_dir, "accuracy_cost_run.json")
    if reuse and os.path.isfile(stamp_path) and os.path.isfile(os.path.join(run_dir, "summary.json")):
        try:
            stamp = json.load(open(stamp_path))
            if stamp.get("argv") == argv and stamp.get("driver_sha256") == sha:
                return json.load(open(os.path.join(run_dir, "summary.json"))), dict(stamp, reused=True)
        except (OSError, ValueError):
            pass
    shutil.rmtree(run_dir, ignore_errors=True)
    cpu0, t0 = children_cpu_seconds(), time.monotonic()
    proc = subprocess.run([driver, "--out", run_dir, *argv], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    info = {"argv": argv, "driver_sha256": sha, "exit_code": proc.returncode,
            "cpu_seconds": children_cpu_seconds() - cpu0, "process_seconds": time.monotonic() - t0,
            "reused": False}
    if proc.returncode == 2:
        message = proc.stdout.strip().splitlines()
        raise BadInput("the driver refused its options: " + (message[-1] if message else "(no message)"))
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, "driver.log"), "w") as f:
        f.write(" ".join([driver, "--out", run_dir, *argv]) + "\n" + proc.stdout)
    info["log_tail"] = proc.stdout.strip().splitlines()[-3:]
    summary = None
    try:
        summary = json.load(open(os.path.join(run_dir, "summary.json")))
    except (OSError, ValueError):
        pass
    with open(stamp_path, "w") as f:
        json.dump(info, f, indent=1)
    return summary, info


ROW_KEYS = ["finished", "stop_reason", "steps", "time_step", "simulated_time", "wall_seconds",
            "particle_steps_per_second", "particles_inserted", "collision_time_shortest",
            "time_step_stability_limit", "mass_fraction", "cv", "phi_bar_mean", "phi_bar_std",
            "max_overlap_ratio", "max_overlap_partner", "energy_balance_error", "neighbour_list_builds",
            "cg_width", "cg_cutoff", "cg_grid"]


def make_row(setting, seed, run_dir, out_dir, summary, info):
    row = {"sweep": setting.sweep, "setting": setting.name, "reference": setting.reference, "seed": seed,
           "options": {k.lstrip("-"): v for k, v in setting.options.items()},
           "run": os.path.relpath(run_dir, out_dir), "exit_code": info["exit_code"],
           "cpu_seconds": info["cpu_seconds"], "process_seconds": info["process_seconds"], "reused": info["reused"]}
    if summary is None:
        row["finished"] = False
        row["stop_reason"] = "no summary.json (exit code %d): %s" % (info["exit_code"], " | ".join(info.get("log_tail", [])))
        return row
    for key in ROW_KEYS:
        if key in summary:
            row[key] = summary[key]
    row.setdefault("finished", False)
    if info["exit_code"] != 0:
        row["finished"] = False
    wall, rate = summary.get("wall_seconds"), summary.get("particle_steps_per_second")
    if finite(wall) and finite(rate):
        row["particle_steps"] = wall * rate
        cpu = info["cpu_seconds"]
        row["particle_steps_per_cpu_second"] = row["particle_steps"] / cpu if cpu > 0 else None
    if finite(summary.get("time_step")) and finite(summary.get("collision_time_shortest")):
        row["time_step_over_collision_time"] = summary["time_step"] / summary["collision_time_shortest"]
    return row


def spread(values):
    values = [v for v in values if finite(v)]
    if not values:
        return None
    return {"values": values, "mean": statistics.fmean(values), "min": min(values), "max": max(values),
            "range": max(values) - min(values), "std": statistics.stdev(values) if len(values) > 1 else 0.0}


def clean(x):
    """JSON without NaN or infinities (null instead)."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    return x


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


# ----------------------------------------------------------------------------------------------

def main(argv):
    try:
        args = parse_command_line(argv)
    except BadInput as e:  # pragma: no cover (parse_command_line reports through argparse)
        print(f"{NAME}: error: {e}", file=sys.stderr)
        return 2
    out_dir = os.path.abspath(args.out)
    created = not os.path.exists(out_dir)
    try:
        os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
        os.makedirs(os.path.join(out_dir, "driver"), exist_ok=True)
        driver = os.path.join(out_dir, "driver", os.path.basename(args.driver))
        if os.path.abspath(driver) != args.driver:
            shutil.copy2(args.driver, driver + ".tmp")
            os.replace(driver + ".tmp", driver)
    except OSError as e:
        print(f"{NAME}: error: option --out: cannot write into {args.out}: {e.strerror}", file=sys.stderr)
        return 2
    sha = sha256_of(driver)
    sweeps = ["time-step", "skin", "cg"] if args.sweep == "all" else [args.sweep]
    started, load_start = time.time(), os.getloadavg()

    def log(text):
        if not args.quiet:
            print(f"{NAME}: {text}", file=sys.stderr, flush=True)

    # Plan: per sweep its settings (reference first) and the seeds at the reference; identical
    # command lines are run once.
    plan = []
    for sweep in sweeps:
        settings = settings_of(sweep, args.ratios)
        reference = next(s for s in settings if s.reference)
        for s in [reference] + [s for s in settings if s is not reference]:
            plan.append((s, 1))
        for seed in args.seeds:
            if seed != 1:
                plan.append((Setting(sweep, reference.name, reference.options, True), seed))
    done = {}  # argv tuple -> (run_dir, summary, info)
    distinct = len({tuple(driver_arguments(args.scene, args.passthrough, s.options, args.threads, seed)) for s, seed in plan})
    results = []
    try:
        for setting, seed in plan:
            argv_run = driver_arguments(args.scene, args.passthrough, setting.options, args.threads, seed)
            key = tuple(argv_run)
            if key not in done:
                run_dir = os.path.join(out_dir, "runs", directory_name(setting.name, seed))
                log(f"run {len(done) + 1}/{distinct}: {setting.name}, seed {seed} -> {run_dir}")
                summary, info = run_driver(driver, sha, run_dir, argv_run, args.reuse)
                done[key] = (run_dir, summary, info)
                if summary is not None:
                    log(f"  {'reused' if info['reused'] else 'done'}: wall {summary.get('wall_seconds', float('nan')):.1f} s, "
                        f"cpu {info['cpu_seconds']:.1f} s, MF {100 * (summary.get('mass_fraction') or float('nan')):.2f} %, "
                        f"finished {summary.get('finished')}")
                else:
                    log(f"  failed: exit code {info['exit_code']}")
            run_dir, summary, info = done[key]
            results.append(make_row(setting, seed, run_dir, out_dir, summary, info))
    except BadInput as e:
        print(f"{NAME}: error: {e}", file=sys.stderr)
        if created:  # like the drivers: no output folder left behind after bad input
            shutil.rmtree(out_dir, ignore_errors=True)
        return 2

    # Per sweep: rows, cost against the reference, seed spread, marks beyond chaos.
    report = {"driver": NAME, "scene": args.scene, "threads": args.threads, "sweep": args.sweep}
    all_rows, all_seed_rows, spreads, texts_plain, texts_md = [], [], {}, [], []
    reference_row = None
    for sweep in sweeps:
        order = [s.name for s in settings_of(sweep, args.ratios)]
        rows = sorted((r for r in results if r["sweep"] == sweep and r["seed"] == 1), key=lambda r: order.index(r["setting"]))
        ref = next(r for r in rows if r["reference"])
        reference_row = reference_row or ref
        seed_rows = [ref] + [r for r in results if r["sweep"] == sweep and r["seed"] != 1]
        sp = None
        if len(seed_rows) > 1:
            sp = {"seeds": [r["seed"] for r in seed_rows],
                  **{key: spread([r.get(key) for r in seed_rows]) for key in SPREAD_KEYS}}
        for r in rows:
            if finite(r.get("cpu_seconds")) and finite(ref.get("cpu_seconds")) and ref["cpu_seconds"] > 0:
                r["cost"] = r["cpu_seconds"] / ref["cpu_seconds"]
            marks = {}
            for key in SPREAD_KEYS:
                if sp and sp.get(key) and finite(r.get(key)) and finite(ref.get(key)):
                    r[f"{key}_minus_reference"] = r[key] - ref[key]
                    marks[key] = abs(r[key] - ref[key]) > sp[key]["range"]
            r["beyond_chaos"] = marks
        if sweep == "cg":
            mfs = {r.get("mass_fraction") for r in rows}
            sp_note = ("the dynamics of all CG runs are identical (MF equal in every run): only the analysis differs"
                       if len(mfs) == 1 else "WARNING: MF differs between the CG runs, so their dynamics differ")
        else:
            sp_note = None
        spreads[sweep] = sp
        header, body = table_rows(sweep, rows, sp)
        title = f"{sweep} sweep, {args.scene} scene, {args.threads} thread(s)"
        notes = [spread_text(sp, [c[2] for c in COLUMNS[sweep]])] + ([sp_note] if sp_note else [])
        if sweep != "cg":
            notes.append("cost: cpu seconds over those of the reference; energy resid.: summary energy_balance_error "
                         "(tool work - dissipated - change of kinetic, potential and elastic energy - removed, over the tool work)")
        texts_plain.append(title + "\n" + plain_table(header, body) + "\n" + "\n".join(notes))
        texts_md.append(f"**{title}**\n\n" + markdown_table(header, body) + "\n\n" + "\n".join(notes))
        all_rows += rows
        all_seed_rows += [r for r in seed_rows]
        if sweep == "cg":
            report["cg_dynamics_identical"] = len(mfs) == 1

    report["particle_steps_per_second"] = reference_row.get("particle_steps_per_second")
    report["particle_steps_per_cpu_second"] = reference_row.get("particle_steps_per_cpu_second")
    report["reference"] = {s: next(r["setting"] for r in all_rows if r["sweep"] == s and r["reference"]) for s in sweeps}
    report["rows"] = all_rows
    report["seed_runs"] = all_seed_rows
    report["seed_spread"] = spreads if len(sweeps) > 1 else spreads[sweeps[0]]
    report["finished"] = all(r.get("finished") for r in all_rows + all_seed_rows)
    report["driver_binary"] = args.driver
    report["driver_sha256"] = sha
    report["driver_options"] = [t for pair in args.passthrough for t in pair if t is not None]
    report["scene_options"] = [t for pair in SCENES[args.scene] for t in pair]
    report["command"] = [os.path.relpath(os.path.abspath(__file__))] + argv
    report["machine"] = {"nproc": os.cpu_count(), "cpu_model": cpu_model(), "load_average_start": list(load_start),
                         "load_average_end": list(os.getloadavg()), "nice": os.nice(0)}
    report["wall_seconds"] = time.time() - started
    # the driver processes' own times, over the distinct runs (with --reuse: of the earlier runs too)
    report["runs"] = len(done)
    report["runs_process_seconds"] = sum(info["process_seconds"] for _, _, info in done.values())
    report["runs_cpu_seconds"] = sum(info["cpu_seconds"] for _, _, info in done.values())
    report["runs_reused"] = sum(1 for _, _, info in done.values() if info.get("reused"))
    write_atomically(os.path.join(out_dir, "summary.json"), json.dumps(clean(report), indent=1, allow_nan=False) + "\n")
    text = "\n\n".join(texts_plain)
    write_atomically(os.path.join(out_dir, "table.txt"), text + "\n")
    write_atomically(os.path.join(out_dir, "table.md"), "\n\n".join(texts_md) + "\n")
    print(text)
    if not report["finished"]:
        for r in all_rows + all_seed_rows:
            if not r.get("finished"):
                print(f"{NAME}: run {r['run']} did not finish: {r.get('stop_reason', 'exit code %d' % r['exit_code'])}",
                      file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
