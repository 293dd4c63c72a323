"""Study calibrate: finds the value of one driver option for which the seed mean of a result in the
driver's summary.json reaches a target, with a bracketing root finder (root_bracket.py).

  Study calibrate --driver ParticleWallImpact --vary mu-s --range 0.02:0.15 \\
      --target rebound_angle_deg=31.5 --tolerance 0.05 --seeds 1 --set angle=30

Each evaluation runs the driver --seeds times (--seed 1..N) at one value, as cases of the
calibration's folder (OUT/cases/VARYVALUE_seedK/), locally (--jobs workers) or as one SLURM job
array; both ends of the range first (together). It stops when |mean - target| <= --tolerance or
the bracket is narrower than --resolution. A rerun of the same command reuses every finished case.

Exit codes: 0 found (within the tolerance, or the bracket narrower than the resolution), 1 a case
or the scheduler failed, 2 bad input (the message names the option), 3 the target is outside what
the range reaches, 4 --max-iterations reached first (rerun with more to go on), 130 interrupted.
"""
import argparse
import csv
import difflib
import math
import os
import shutil
import subprocess
import sys
import tempfile

import case_runner
import root_bracket
from drivers import DriverInfo, find_driver, run_checks
from study_file import RESERVED, STUDY_NAME, StudyError

EXIT_UNREACHABLE, EXIT_NOT_CONVERGED, EXIT_INTERRUPTED = 3, 4, 130
EXIT_OF = {root_bracket.CONVERGED: 0, root_bracket.RESOLUTION: 0, root_bracket.UNREACHABLE: EXIT_UNREACHABLE,
           root_bracket.MAX_ITERATIONS: EXIT_NOT_CONVERGED}


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise StudyError(message)


class CaseFailure(Exception):
    """A case failed, gave no target value, or the scheduler failed: exit code 1."""


def make_parser():
    p = Parser(prog="Study calibrate", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--driver", required=True, help="driver name (build tree's Drivers/*/, then PATH) or path")
    p.add_argument("--vary", required=True, metavar="OPTION", help="the driver option to calibrate (e.g. mu-r)")
    p.add_argument("--range", required=True, metavar="LO:HI", help="its search range, LO < HI (negative: --range=-1:1)")
    p.add_argument("--target", required=True, metavar="KEY=VALUE",
                   help="a number of the driver's summary.json and the value to reach (nested keys: energy.dissipated)")
    p.add_argument("--tolerance", required=True, type=float, help="stop when |seed mean - target| <= this")
    p.add_argument("--seeds", type=int, default=1, help="runs per evaluation, with --seed 1..N (default 1)")
    p.add_argument("--resolution", type=float,
                   help="stop when the bracket is narrower than this (default (HI - LO) / 1000)")
    p.add_argument("--max-iterations", type=int, default=20,
                   help="evaluations inside the range at most, after its two ends (default 20)")
    p.add_argument("--method", choices=["illinois", "bisection"], default="illinois",
                   help="next point: Illinois (regula falsi) or the bracket's midpoint (default illinois)")
    p.add_argument("--set", "--fixed", dest="set", action="append", default=[], metavar="KEY=VALUE",
                   help="a driver option for every run (repeatable)")
    p.add_argument("--out", help="calibration folder (default out/study/NAME)")
    p.add_argument("--name", help="default calibrate-DRIVER-OPTION; the folder is out/study/NAME")
    p.add_argument("--jobs", type=int, help="runs at once (local: workers, default 1; slurm: array tasks running)")
    p.add_argument("--scheduler", "--backend", dest="scheduler", choices=["local", "slurm"], default="local")
    p.add_argument("--sbatch-option", action="append", default=[], metavar="OPT", help="extra sbatch option")
    p.add_argument("--replace", action="store_true", help="rerun finished cases that ran with other options")
    return p


def finite(text, where):
    try:
        value = float(text)
    except ValueError:
        raise StudyError(f"{where}: '{text}' is not a number")
    if not math.isfinite(value):
        raise StudyError(f"{where}: '{text}' is not a finite number")
    return value


def value_text(x):
    """The text a value is run with (and names its folders by): 6 significant digits."""
    return f"{x:.6g}"


def summary_value(summary, key):
    """summary[key] as a float (dots reach into objects), None if missing or not a number."""
    value = summary
    for part in key.split("."):
        value = value.get(part) if isinstance(value, dict) else None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def numeric_keys(summary, prefix=""):
    for key, value in summary.items():
        if isinstance(value, dict):
            yield from numeric_keys(value, prefix + key + ".")
        elif summary_value(summary, key) is not None:
            yield prefix + key


class Settings:
    """The checked command line: everything a calibration is, before anything runs."""

    def __init__(self, args):
        if args.seeds < 1:
            raise StudyError(f"option --seeds: {args.seeds} is out of range; allowed: seeds >= 1")
        if not args.tolerance > 0 or not math.isfinite(args.tolerance):
            raise StudyError(f"option --tolerance: {args.tolerance:g} is out of range; allowed: tolerance > 0")
        if args.jobs is not None and args.jobs < 1:
            raise StudyError(f"option --jobs: {args.jobs} is out of range; allowed: jobs >= 1")
        if args.max_iterations < 1:
            raise StudyError(f"option --max-iterations: {args.max_iterations} is out of range; allowed: >= 1")
        lo_text, sep, hi_text = args.range.partition(":")
        if not sep:
            raise StudyError(f"option --range: '{args.range}' is not LO:HI")
        self.lo, self.hi = finite(lo_text, "option --range"), finite(hi_text, "option --range")
        if not self.lo < self.hi:
            raise StudyError(f"option --range: {args.range}: LO must be below HI")
        self.resolution = (self.hi - self.lo) / 1000 if args.resolution is None else args.resolution
        if not self.resolution > 0 or not math.isfinite(self.resolution):
            raise StudyError(f"option --resolution: {self.resolution:g} is out of range; allowed: resolution > 0")
        key, sep, value = args.target.partition("=")
        if not sep or not key.strip():
            raise StudyError(f"option --target: '{args.target}' is not KEY=VALUE")
        self.key, self.target = key.strip(), finite(value.strip(), "option --target")
        self.tolerance, self.seeds, self.method = args.tolerance, args.seeds, args.method
        self.max_iterations, self.vary = args.max_iterations, args.vary
        self.fixed = {}
        for text in args.set:
            k, sep, v = text.partition("=")
            if not sep or not k.strip():
                raise StudyError(f"option --set: '{text}' is not KEY=VALUE")
            self.fixed[k.strip()] = v.strip()
        for k in self.fixed:
            if k in RESERVED or k == "seed" or k == self.vary:
                raise StudyError(f"option --set: {k} is set by the calibration (--out, --seeds, --vary); remove it")
        found = find_driver(args.driver, os.getcwd())
        if found is None:
            raise StudyError(f"option --driver: driver '{args.driver}' not found (looked in build/Drivers/*/ and on "
                             "PATH); build it, or give a path")
        self.info = DriverInfo(found)
        self.driver = os.path.basename(found)
        if self.vary in RESERVED or self.vary == "seed" or self.vary not in self.info.options:
            raise StudyError(f"option --vary: '{self.vary}' is not an option of {self.driver} that a calibration "
                             f"can vary (see {found} --help)")
        if self.vary in self.info.flags:
            raise StudyError(f"option --vary: '{self.vary}' is a switch of {self.driver}, not a number")
        self.has_seed = "seed" in self.info.options
        if self.seeds > 1 and not self.has_seed:
            raise StudyError(f"option --seeds: {self.driver} has no --seed option; use --seeds 1")
        self.info.arguments(self.fixed, "option --set")  # unknown options and bad switch values
        name = args.name or f"calibrate-{self.driver}-{self.vary}"
        if not STUDY_NAME.fullmatch(name):
            raise StudyError(f"option --name: {name!r} is not a plain folder name (letters, digits, . + _ -)")
        self.name, self.out = name, os.path.abspath(args.out or os.path.join("out", "study", name))
        self.scheduler, self.jobs, self.sbatch = args.scheduler, args.jobs, args.sbatch_option

    def options(self, text, seed):
        options = dict(self.fixed, **{self.vary: text})
        if self.has_seed:
            options["seed"] = str(seed)
        return options

    def to_json(self):
        return {"driver": self.info.path, "vary": self.vary, "range": [self.lo, self.hi], "target_key": self.key,
                "target": self.target, "tolerance": self.tolerance, "seeds": self.seeds,
                "resolution": self.resolution, "max_iterations": self.max_iterations, "method": self.method,
                "fixed": self.fixed, "scheduler": self.scheduler}


def check_ends(settings):
    """The driver checks its options at both ends of the range (DRIVER --check)."""
    if not settings.info.supports_check:
        return
    texts = [value_text(settings.lo), value_text(settings.hi)]
    results = run_checks([(settings.info, settings.info.arguments(settings.options(t, 1), "")) for t in texts])
    for text, (code, message) in zip(texts, results):
        if code is None or code not in (0, 2):
            raise StudyError(f"`{settings.driver} --check` failed at {settings.vary} = {text}: {message or 'no message'}")
        if code == 2:
            named = [k for k in settings.fixed if f"--{k}" in message]
            where = f"option --set {named[0]}" if named and f"--{settings.vary}" not in message else "option --range"
            raise StudyError(f"{where}: {settings.driver} refuses {settings.vary} = {text}: \"{message}\"")


def check_target_key(settings, summary):
    if summary_value(summary, settings.key) is None:
        keys = list(numeric_keys(summary))
        close = difflib.get_close_matches(settings.key, keys, n=3, cutoff=0.5)
        raise StudyError(f"option --target: '{settings.key}' is not a number in {settings.driver}'s summary.json"
                         + (f"; did you mean {', '.join(close)}?" if close else "")
                         + f" ({len(keys)} numeric keys, e.g. {', '.join(keys[:8])})")


def probe_summary(settings):
    """The summary.json of a finished case in the folder, else of one run at the range's low end
    (seed 1) in a temporary folder that is removed: the target key is checked before any output."""
    cases = os.path.join(settings.out, "cases")
    for name in sorted(os.listdir(cases)) if os.path.isdir(cases) else []:
        if case_runner.state(os.path.join(cases, name))[0] == "finished":
            return case_runner.read_json(os.path.join(cases, name, "summary.json"))
    scratch = tempfile.mkdtemp(prefix="calibrate-probe-")
    try:
        args = settings.info.arguments(settings.options(value_text(settings.lo), 1), "")
        result = subprocess.run([settings.info.path, "--out", scratch, "--quiet", "--overwrite"] + args,
                                capture_output=True, text=True, errors="replace", stdin=subprocess.DEVNULL)
        summary = case_runner.read_json(os.path.join(scratch, "summary.json"))
        if result.returncode != 0 or not isinstance(summary, dict):
            last = (result.stderr.strip().splitlines() or ["no message"])[-1]
            raise CaseFailure(f"the probe run at {settings.vary} = {value_text(settings.lo)} failed "
                              f"({case_runner.describe_exit(result.returncode)}): {last}")
        return summary
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


class SeedRuns:
    """Runs the seeds of values as cases of the calibration folder and reads their results."""

    def __init__(self, settings):
        self.s = settings
        self.table = {"name": settings.name, "source": "calibrate", "out": settings.out,
                      "factors": {settings.vary: [], "seed": [str(k) for k in range(1, settings.seeds + 1)]},
                      "fixed": settings.fixed, "tools": {}, "sbatch_options": settings.sbatch, "cases": []}
        self.by_value = {}
        self.ran = 0  # cases run by this call (the others were finished before)

    def entries(self, text):
        if text not in self.by_value:
            self.table["factors"][self.s.vary].append(text)
            made = []
            for seed in range(1, self.s.seeds + 1):
                options = self.s.options(text, seed)
                name = f"{self.s.vary}{text}_seed{seed}"
                made.append({"index": len(self.table["cases"]), "name": name, "tool": None,
                             "driver": self.s.info.path, "factors": {self.s.vary: text, "seed": str(seed)},
                             "options": options, "args": self.s.info.arguments(options, f"case {name}"),
                             "restart": self.s.info.supports_restart})
                self.table["cases"].append(made[-1])
            self.by_value[text] = made
        return self.by_value[text]

    def state(self, entry):
        return case_runner.state(case_runner.case_dir(self.s.out, entry["name"]), entry["args"])

    def run(self, entries):
        """Runs the entries that are not finished (the local pool, or one job array)."""
        todo = [e for e in entries if self.state(e) != ("finished", False)]
        if not todo:
            return
        case_runner.write_json(os.path.join(self.s.out, "study.json"), self.table)
        self.ran += len(todo)
        if self.s.scheduler == "local":
            import local_pool
            subset = dict(self.table, cases=todo)  # workers index study.json, which holds every case
            _, _, not_run = local_pool.run(subset, self.s.out, self.s.jobs or 1)
            if not_run:
                raise KeyboardInterrupt
            return
        import slurm_backend
        try:
            job = slurm_backend.submit(self.table, todo, self.s.jobs, self.s.sbatch)
            slurm_backend.wait(self.table, todo, job)
        except slurm_backend.SlurmError as e:
            raise CaseFailure(str(e))

    def evaluate(self, xs):
        """root_bracket's evaluate: the seeds of each x (all in one batch) -> Points."""
        texts = [value_text(x) for x in xs]
        batch = [e for t in texts for e in self.entries(t)]
        self.run(batch)
        points = []
        for text in texts:
            results = []
            for entry in self.entries(text):
                folder = case_runner.case_dir(self.s.out, entry["name"])
                if self.state(entry)[0] != "finished":
                    raise CaseFailure(f"case {entry['name']} did not finish: "
                                      f"{case_runner.failure_reason(folder) or 'see ' + folder}")
                value = summary_value(case_runner.read_json(os.path.join(folder, "summary.json")), self.s.key)
                if value is None:
                    raise CaseFailure(f"case {entry['name']}: its summary.json has no number '{self.s.key}'")
                results.append(value)
            n = len(results)
            mean = sum(results) / n
            std = math.sqrt(sum((r - mean) ** 2 for r in results) / (n - 1)) if n > 1 else 0.0
            data = {"value": float(text), "value_text": text, "cases": [e["name"] for e in self.entries(text)],
                    "seed_results": results, "mean": mean, "std": std, "stderr": std / math.sqrt(n)}
            points.append(root_bracket.Point(float(text), mean - self.s.target, data["stderr"], data))
        return points


class History:
    """calibration.json and calibration.csv, rewritten after each evaluation."""

    def __init__(self, settings):
        self.s, self.rows = settings, []

    def add(self, point, lower, upper):
        row = dict(point.data, step=len(self.rows), residual=point.f, bracket=[lower.x, upper.x])
        self.rows.append(row)
        self.write()

    def write(self, result=None):
        record = {"settings": self.s.to_json(), "evaluations": self.rows}
        if result:
            record["result"] = result
        case_runner.write_json(os.path.join(self.s.out, "calibration.json"), record)
        seeds = [f"seed_{k}" for k in range(1, self.s.seeds + 1)]
        path = os.path.join(self.s.out, "calibration.csv")
        with open(path + ".tmp", "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["step", self.s.vary, "mean", "std", "stderr", "residual", "bracket_lo", "bracket_hi"]
                            + seeds)
            for r in self.rows:
                writer.writerow([r["step"], r["value_text"], repr(r["mean"]), repr(r["std"]), repr(r["stderr"]),
                                 repr(r["residual"]), repr(r["bracket"][0]), repr(r["bracket"][1])]
                                + [repr(v) for v in r["seed_results"]])
        os.replace(path + ".tmp", path)


def describe(settings, outcome):
    """The result record and the lines that say it."""
    s, best = settings, outcome.best
    total, seeds, stop = outcome.uncertainty(s.tolerance)
    slope, over = outcome.slope(), [p.x for p in outcome.slope_bracket()]
    lower, upper = outcome.lower, outcome.upper
    result = {"status": outcome.status, "value": best.x, "uncertainty": total, "uncertainty_seeds": seeds,
              "uncertainty_stop": stop, "slope": slope, "slope_over": over, "mean": best.data["mean"], "std": best.data["std"],
              "stderr": best.data["stderr"], "bracket": [lower.x, upper.x], "evaluations": len(outcome.points),
              "runs": len(outcome.points) * s.seeds}
    at = f"mean {s.key} = {best.data['mean']:.6g} (seed std {best.data['std']:.3g}, {s.seeds} seeds)"
    if outcome.status == root_bracket.UNREACHABLE:
        side = "below" if lower.f < 0 else "above"
        result["message"] = (f"the target {s.key} = {s.target:g} is outside what the range reaches: the mean is "
                             f"{lower.data['mean']:.6g} at {s.vary} = {lower.data['value_text']} and "
                             f"{upper.data['mean']:.6g} at {s.vary} = {upper.data['value_text']}, both {side} it; "
                             "widen --range or check the target")
        return result, [f"calibrate: error: {result['message']}"]
    plus = f"+- {total:.3g}" if total is not None else "+- unknown (no slope: both bracket ends give the same mean)"
    how = {root_bracket.CONVERGED: f"|mean - target| = {abs(best.f):.3g} <= tolerance {s.tolerance:g}",
           root_bracket.RESOLUTION: f"the bracket [{lower.x:g}, {upper.x:g}] is narrower than the resolution "
                                    f"{s.resolution:g}; |mean - target| = {abs(best.f):.3g} (noise, or a jump)",
           root_bracket.MAX_ITERATIONS: f"not converged after --max-iterations {s.max_iterations}: |mean - target| "
                                        f"= {abs(best.f):.3g}; rerun with a larger --max-iterations to go on"}
    result["message"] = f"{s.vary} = {value_text(best.x)} {plus}: {how[outcome.status]}"
    lines = [f"calibrate: {'found' if outcome.status != root_bracket.MAX_ITERATIONS else 'stopped'}: {result['message']}",
             f"calibrate: there {at}; bracket [{lower.x:g}, {upper.x:g}], slope "
             + (f"{slope:.4g} per unit of {s.vary} (over [{over[0]:g}, {over[1]:g}])" if slope is not None
                else "unknown")]
    if total is not None:
        lines.append(f"calibrate: uncertainty {total:.3g} = seeds {seeds:.3g} (standard error / |slope|) (+) "
                     f"stopping rule {stop:.3g}")
    if best.stderr > s.tolerance:
        lines.append(f"calibrate: note: the seeds' standard error of the mean ({best.stderr:.3g}) exceeds the "
                     f"tolerance; more --seeds or a larger --tolerance")
    return result, lines


def check_earlier(settings, replace):
    """A folder that holds finished cases run with other options is refused unless --replace."""
    earlier = case_runner.read_json(os.path.join(settings.out, "calibration.json"))
    if not isinstance(earlier, dict) or replace:
        return
    before = dict(earlier.get("settings") or {})
    now = settings.to_json()
    before["driver"], now["driver"] = (os.path.basename(str(d)) for d in (before.get("driver"), now["driver"]))
    changed = [k for k in ("driver", "vary", "fixed") if before.get(k) != now[k]]  # the driver by name
    if changed:
        raise StudyError(f"{settings.out} holds a calibration with other {', '.join(changed)} "
                         f"({', '.join(f'{k}: {before.get(k)}' for k in changed)}); use another --out, or --replace")


def run(argv):
    import study  # the folder lock, as for a study
    args = make_parser().parse_args(argv)
    settings = Settings(args)
    check_ends(settings)
    check_earlier(settings, args.replace)
    check_target_key(settings, probe_summary(settings))
    lock = study.lock_folder(settings.out)
    if lock is None:
        raise CaseFailure(f"another Study is writing {settings.out}")
    import slurm_backend
    job = slurm_backend.active_job(settings.out)
    if job:
        raise CaseFailure(f"SLURM job {job} of this folder still runs (squeue -j {job}); wait for it or scancel it")
    print(f"calibrate: {settings.driver}, {settings.vary} in [{settings.lo:g}, {settings.hi:g}], target "
          f"{settings.key} = {settings.target:g} +- {settings.tolerance:g}, {settings.seeds} seed(s) per value; "
          f"folder {settings.out}", flush=True)
    runs, history = SeedRuns(settings), History(settings)

    def show(point, lower, upper):
        history.add(point, lower, upper)
        d = point.data
        print(f"calibrate: step {len(history.rows) - 1}: {settings.vary} = {d['value_text']}: mean {d['mean']:.6g}"
              f" (std {d['std']:.3g}), residual {point.f:+.4g}, bracket [{lower.x:g}, {upper.x:g}]", flush=True)

    outcome = root_bracket.search(settings.lo, settings.hi, runs.evaluate, settings.tolerance, settings.resolution,
                                  settings.max_iterations, settings.method, lambda x: float(value_text(x)), show)
    result, lines = describe(settings, outcome)
    result["cases_run_now"] = runs.ran
    history.write(result)
    print("\n".join(lines), file=sys.stderr if outcome.status == root_bracket.UNREACHABLE else sys.stdout)
    print(f"calibrate: {runs.ran} case(s) run now, {result['runs'] - runs.ran} finished before; history in "
          f"{os.path.join(settings.out, 'calibration.csv')} and calibration.json")
    return EXIT_OF[outcome.status]


def main(argv):
    try:
        return run(argv)
    except StudyError as e:
        print(f"Study calibrate: error: {e}", file=sys.stderr)
        return 2
    except CaseFailure as e:
        print(f"Study calibrate: error: {e}; rerun the same command to retry what failed", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("calibrate: interrupted; rerun the same command to go on", file=sys.stderr)
        return EXIT_INTERRUPTED
