#!/usr/bin/python3
"""Study: runs a parameter study (a full factorial of driver options, or a list or subset of it)
locally with N worker processes or on a SLURM cluster as a job array, and collects the results.

  Study STUDY.ini [--out DIR] [--jobs N]            run here (reruns skip finished cases)
  Study --preset paper --dry-run                    print the case table of the paper's Table 2
  Study STUDY.ini --scheduler slurm [--wait]        one array task per case
  Study collect STUDY.ini | --out DIR               results.csv, results.h5 and figures/
  Study archive STUDY.ini | --out DIR --to FILE     the finished cases' results into one JSON file, which
                                                    --from-archive FILE (on a run or collect) puts back
  Study --run-case I --cases DIR/study.json         run case I alone (what a worker or array task does)
  Study calibrate --driver D --vary OPTION --range LO:HI --target KEY=VALUE --tolerance T [--seeds N]
                                                    find the value of OPTION that gives KEY = VALUE
                                                    (Study calibrate --help; calibrate.py)

Before anything runs (a dry run too), each driver checks the options of the cases (DRIVER --check:
every option and the scene's set-up): every case of a study of up to 40 cases, else one case for each
level of each factor (--check-all: every case; about 0.1 s a case for the paper's scene). A refused
case stops the study with exit code 2, naming the case and the option and quoting the driver.

Exit codes: 0 done, 1 a case or the scheduler failed, 2 bad input (the message names the option).
"""
import argparse
import fcntl
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import case_runner  # noqa: E402
import study_file  # noqa: E402
from drivers import DriverInfo, find_driver, run_checks  # noqa: E402
from study_file import StudyError  # noqa: E402


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise StudyError(message)


def make_parser(collect, command="collect"):
    p = Parser(prog=f"Study {command}" if collect else "Study", description=__doc__,
               epilog="The study file (INI):\n" + study_file.__doc__.split("\n", 2)[2],
               formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", nargs="?", help="the study file (INI: [study], [fixed], [factors], [cases])")
    p.add_argument("--preset", help="a study of Study/presets/ (paper: Table 2, 756 cases; demo: 36 "
                   "cases of the tiny scene, both tools; tiny: 4 blade cases of it; multilayer: 4 cases of "
                   "MultiLayerSpreading; validation, validation-full: docs/validation.md)")
    p.add_argument("--out", help="study folder (default out/study/NAME); cases in OUT/cases/CASE/")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override or add a fixed option of every case (repeatable)")
    p.add_argument("--select", action="append", default=[], metavar="'F=V[|V..] ..'",
                   help="only cases matching all conditions of one --select (repeatable: or-ed)")
    if command == "archive":
        p.add_argument("--to", required=True, metavar="FILE",
                       help="the archive to write (JSON; the folder's finished cases are added to it)")
        p.add_argument("--with-restarts", action="store_true",
                       help="also each stopped case's run.restart and run.h5, into FILE-restarts/ (megabytes "
                       "each), so that it resumes from the archive")
        return p
    p.add_argument("--from-archive", metavar="FILE",
                   help="first put the cases of this archive (Study archive) into the study folder, each "
                   "where the folder has not finished it: finished ones are skipped and collected, stopped "
                   "ones resume")
    if collect:
        return p
    p.add_argument("--dry-run", action="store_true", help="print the case table and the count; run nothing")
    p.add_argument("--check-all", action="store_true",
                   help=f"have the driver check every case's options (DRIVER --check); by default, above "
                   f"{FULL_CHECK_LIMIT} cases, one case for each level of each factor")
    p.add_argument("--jobs", type=int, default=None,
                   help="cases at once (local: worker processes, default 1; slurm: most array tasks running)")
    p.add_argument("--scheduler", choices=["local", "slurm"], default="local")
    p.add_argument("--wait", action="store_true", help="slurm: wait for the job array, then collect")
    p.add_argument("--sbatch-option", action="append", default=[], metavar="OPT",
                   help="extra sbatch option (e.g. --sbatch-option=--time=2:00:00); repeatable")
    p.add_argument("--replace", action="store_true",
                   help="rerun finished cases whose folder was run with other options (else: error)")
    p.add_argument("--no-collect", action="store_true", help="do not collect after a local run")
    p.add_argument("--run-case", type=int, metavar="INDEX", help="run case INDEX of --cases and exit")
    p.add_argument("--cases", help="with --run-case: the frozen case table (default OUT/study.json)")
    return p


FULL_CHECK_LIMIT = 40  # up to this many cases each is checked by its driver (--check: about 0.1 s each)


def cases_to_check(entries, check_all):
    """The cases whose options the drivers check: all of them (check_all, or few cases), else for each
    driver a few cases that together hold every level of every factor (chosen greedily: each next
    case the one with the most levels not yet covered), so that a level a driver refuses is found."""
    if check_all or len(entries) <= FULL_CHECK_LIMIT:
        return list(entries)
    chosen = []
    for driver in dict.fromkeys(e["driver"] for e in entries):
        group = [e for e in entries if e["driver"] == driver]
        todo = {item for e in group for item in e["factors"].items()} - set(group[0]["factors"].items())
        chosen.append(group[0])
        while todo:
            best = max(group, key=lambda e: len(todo & set(e["factors"].items())))
            chosen.append(best)
            todo -= set(best["factors"].items())
    return sorted(chosen, key=lambda e: e["index"])


def refused_option(message, options):
    """The option of the case that the driver's message names (--mu-s), None if it names none."""
    named = [k for k in options if re.search(rf"--{re.escape(k)}(?![A-Za-z0-9_-])", message)]
    return max(named, key=len) if named else None


def check_cases(study_name, fixed, entries, infos, check_all):
    """Each driver validates the options of the cases to check (`DRIVER --check`, in parallel);
    a refusal is a StudyError naming the case, the factor or fixed option and quoting the driver."""
    checked = [e for e in cases_to_check(entries, check_all) if infos[e["driver"]].supports_check]
    results = run_checks([(infos[e["driver"]], e["args"]) for e in checked])
    refused = [(entry, code, message) for entry, (code, message) in zip(checked, results) if code != 0]
    if refused:
        entry, code, message = refused[0]
        others = f" ({len(refused) - 1} more of the {len(checked)} cases checked refused too)" \
            if len(refused) > 1 else ""
        driver = os.path.basename(entry["driver"])
        where = f"study {study_name}, case {entry['name']}"
        if code != 2:  # not a refusal: the driver could not run, crashed or hung
            how = case_runner.describe_exit(code) if code is not None else "it could not be run"
            raise StudyError(f"{where}: `{driver} --check` failed ({how}): \"{message or 'no message'}\"{others}")
        key = refused_option(message, entry["options"])
        if key in entry["factors"]:
            what = f"factor {key} = {entry['factors'][key]} is refused"
        elif key is not None:
            what = f"{'fixed ' if key in fixed else ''}option {key} = {entry['options'][key]} is refused"
        else:
            what = "its options (" + " ".join(f"{k}={v}" for k, v in entry["factors"].items()) + ") are refused"
        raise StudyError(f"{where}: {what} by {driver}: \"{message or 'no message'}\"{others}")


def expand(args, check=True):
    """Study file -> the study.json dictionary (drivers resolved, arguments checked against --help and,
    with check, by the drivers themselves: `DRIVER --check`)."""
    if bool(args.study) == bool(args.preset):
        raise StudyError("give a study file or --preset NAME (one of them)")
    path = study_file.preset_path(args.preset) if args.preset else args.study
    study = study_file.load(path, args.set, args.select)
    out = os.path.abspath(args.out or os.path.join("out", "study", study.name))
    infos, entries = {}, []
    for case in study.cases:
        if case.driver not in infos:
            found = find_driver(case.driver, os.path.dirname(study.source))
            if found is None:
                raise StudyError(f"driver '{case.driver}' not found (looked in {os.path.join('build', 'Drivers')}"
                                 "/*/ and on PATH); build it, or give a path")
            infos[case.driver] = DriverInfo(found)
        info = infos[case.driver]
        entry = case.to_json()
        entry.update(driver=info.path, restart=info.supports_restart,
                     args=info.arguments(case.options, f"study {study.name}, case {case.name}"))
        entries.append(entry)
    if check:
        by_path = {info.path: info for info in infos.values()}
        check_cases(study.name, study.fixed, entries, by_path, getattr(args, "check_all", False))
    return {"name": study.name, "source": study.source, "out": out, "factors": study.factors,
            "fixed": study.fixed, "tools": study.tools, "sbatch_options": study.sbatch_options, "cases": entries}


def print_table(study_json):
    """The case table: index, folder state, driver and the factor levels; then the count."""
    names = list(study_json["factors"])
    rows = [["#", "state", "driver"] + names + ["folder"]]
    for e in study_json["cases"]:
        current, changed = case_state(study_json, e)
        rows.append([str(e["index"]), current + ("*" if changed else ""), os.path.basename(e["driver"])]
                    + [e["factors"].get(n, "") for n in names] + [e["name"]])
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for r in rows:
        print("  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip())
    fixed = " ".join(f"{k}={v}" for k, v in study_json["fixed"].items())
    print(f"{len(study_json['cases'])} cases of study {study_json['name']} in {study_json['out']}/cases"
          + (f"; fixed: {fixed}" if fixed else ""))
    if any(r[1].endswith("*") for r in rows[1:]):
        print("(*: the folder was run with other options; --replace reruns it)")


def case_state(study_json, entry):
    return case_runner.state(case_runner.case_dir(study_json["out"], entry["name"]), entry["args"])


def check_changed(study_json, replace):
    changed = [e["name"] for e in study_json["cases"] if case_state(study_json, e) == ("finished", True)]
    if changed and not replace:
        raise StudyError(f"{len(changed)} finished case(s) in {study_json['out']} were run with other options "
                         f"(first: {changed[0]}); use another --out, or --replace to rerun them")


def lock_folder(out):
    """One Study at a time writes a study folder (its study.json, its cases): returns the held lock."""
    os.makedirs(out, exist_ok=True)
    lock = open(os.path.join(out, "study.lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        lock.close()
        return None
    return lock


def read_study_json(path, where):
    """A study.json written by Study (the frozen case table): a StudyError if it is not one."""
    study_json = case_runner.read_json(path)
    keys = {"index", "name", "tool", "driver", "factors", "args"}
    if not isinstance(study_json, dict) or not isinstance(study_json.get("out"), str) \
            or not isinstance(study_json.get("cases"), list) \
            or not all(isinstance(e, dict) and keys <= set(e) for e in study_json["cases"]):
        raise StudyError(f"{where}: {path} is not a case table written by Study (study.json: JSON with 'out' and "
                         "'cases'); rerun the study to rewrite it")
    for key, default in (("name", "study"), ("factors", {}), ("fixed", {})):
        study_json.setdefault(key, default)
    return study_json


def run_case(args):
    cases_file = args.cases or (os.path.join(args.out, "study.json") if args.out else None)
    if not cases_file:
        raise StudyError("option --run-case needs --cases FILE or --out DIR (with DIR/study.json)")
    study_json = read_study_json(cases_file, "option --cases")
    if not 0 <= args.run_case < len(study_json["cases"]):
        raise StudyError(f"option --run-case: {args.run_case} is out of range; allowed: 0 <= run-case <= "
                         f"{len(study_json['cases']) - 1}")
    return case_runner.run(study_json["cases"][args.run_case], study_json["out"], parent=os.getppid())


def run(args):
    if args.run_case is not None:
        return run_case(args)
    if args.jobs is not None and args.jobs < 1:
        raise StudyError(f"option --jobs: {args.jobs} is out of range; allowed: jobs >= 1")
    if args.wait and args.scheduler != "slurm":
        raise StudyError("option --wait: only with --scheduler slurm")
    study_json = expand(args)
    if args.dry_run:
        print_table(study_json)
        return 0
    lock = lock_folder(study_json["out"])
    if lock is None:
        print(f"Study: error: another Study is writing {study_json['out']}", file=sys.stderr)
        return 1
    import slurm_backend
    job = slurm_backend.active_job(study_json["out"])
    if job:
        print(f"Study: error: SLURM job {job} of this study still runs (squeue -j {job}); wait for it or "
              f"scancel it", file=sys.stderr)
        return 1
    if args.from_archive:
        import archive
        archive.restore(study_json, args.from_archive)
    check_changed(study_json, args.replace)
    case_runner.write_json(os.path.join(study_json["out"], "study.json"), study_json)
    return run_slurm(args, study_json) if args.scheduler == "slurm" else run_local(args, study_json)


def run_local(args, study_json):
    import collect
    import local_pool
    finished, failed, other = local_pool.run(study_json, study_json["out"], args.jobs or 1)
    if not args.no_collect:
        collect.collect(study_json)
    return 0 if failed == 0 and other == 0 else 1


def run_slurm(args, study_json):
    """Submits the cases not finished as one job array; with --wait waits for it, then collects."""
    import collect
    import slurm_backend
    todo = [e for e in study_json["cases"] if case_state(study_json, e) != ("finished", False)]
    if not todo:
        print("study: every case is finished; nothing to submit")
    else:
        try:
            job = slurm_backend.submit(study_json, todo, args.jobs,
                                       study_json["sbatch_options"] + args.sbatch_option)
            if not args.wait:
                print(f"study: `squeue -j {job}` shows it; then `Study collect --out {study_json['out']}`")
                return 0
            slurm_backend.wait(study_json, todo, job)
        except slurm_backend.SlurmError as e:
            print(f"Study: error: {e}", file=sys.stderr)
            return 1
    rows = collect.collect(study_json)
    return 0 if all(r["status"] == "finished" for r in rows) else 1


def main(argv):
    if argv[:1] == ["calibrate"]:
        import calibrate
        return calibrate.main(argv[1:])
    try:
        if argv[:1] in (["collect"], ["archive"]):
            args = make_parser(collect=True, command=argv[0]).parse_args(argv[1:])
            if args.study or args.preset:
                study_json = expand(args, check=False)  # collecting runs nothing: no driver checks
            elif args.out and os.path.isfile(os.path.join(args.out, "study.json")):
                study_json = read_study_json(os.path.join(args.out, "study.json"), argv[0])
            else:
                raise StudyError(f"{argv[0]}: give the study file (or --preset) or --out DIR of a study that ran")
            import archive
            if argv[0] == "archive":
                finished, stopped, total = archive.write(study_json, args.to, args.with_restarts)
                print(f"study: {finished} finished case(s) of {study_json['out']} archived"
                      + (f", {stopped} stopped one(s) with their restart files" if args.with_restarts else "")
                      + f"; {args.to} holds {total}")
                return 0
            if args.from_archive:
                os.makedirs(study_json["out"], exist_ok=True)
                archive.restore(study_json, args.from_archive)
            study_file = os.path.join(study_json["out"], "study.json")
            if os.path.isdir(study_json["out"]) and not os.path.isfile(study_file):
                # the folder holds the study's cases now: its case table (with the fixed options) says which
                case_runner.write_json(study_file, study_json)
            import collect
            collect.collect(study_json)
            return 0
        return run(make_parser(collect=False).parse_args(argv))
    except StudyError as e:
        print(f"Study: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # e.g. piped into head
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
