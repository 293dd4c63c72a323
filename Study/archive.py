"""The finished cases of a study in one small JSON file, to commit beside the code or carry to another
machine, and back into a study folder: a later run skips them, collect counts them.

An archive holds, per case name, what was run (the driver's arguments and factors), how long each
attempt took, and the case's summary.json: all that collect reads. Paths into the study folder are
kept as $STUDY/..., and become the folder it is restored into. With --with-restarts a stopped
case's restart file and the run.h5 it resumes (in FILE-restarts/, megabytes each) are kept too, so
that a run too long for one sitting resumes elsewhere; they are removed from there once the case
is archived finished; otherwise run files (run.h5, restarts) stay out.
`Study archive --out DIR --to FILE` writes it (adding to a FILE that exists); `--from-archive
FILE` on a run or on collect puts its cases into the study folder first.
"""
import json
import os
import shutil

import case_runner
from study_file import StudyError

FORMAT = "dpm-study-archive-1"
STUDY_FOLDER = "$STUDY"  # stands for the study folder in an archive's paths


def replace_prefix(value, old, new):
    """value with every string that starts with the folder `old` starting with `new` instead."""
    if isinstance(value, dict):
        return {k: replace_prefix(v, old, new) for k, v in value.items()}
    if isinstance(value, list):
        return [replace_prefix(v, old, new) for v in value]
    if isinstance(value, str) and (value == old or value.startswith(old + "/")):
        return new + value[len(old):]
    return value


RESUME_FILES = ("run.restart", "run.h5")  # what a driver's --restart needs in the case folder


def restart_folder(path):
    return os.path.splitext(path)[0] + "-restarts"


def kept_file(path, case, name):
    """Where the archive at path keeps file `name` (run.restart, run.h5) of a stopped case."""
    return os.path.join(restart_folder(path), case + os.path.splitext(name)[1])


def copy_atomically(source, target):
    shutil.copyfile(source, target + ".tmp")
    os.replace(target + ".tmp", target)


def read(path, option):
    """The archive at path as {name: record}; a StudyError naming the option if it is not one.
    A record is a finished case (with "summary") or an unfinished one (with "restart")."""
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise StudyError(f"option {option}: cannot read {path}: {e.strerror}")
    except ValueError:
        raise StudyError(f"option {option}: {path} is not JSON; give a file written by `Study archive`")
    if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("cases"), dict) \
            or not all(isinstance(r, dict) and isinstance(r.get("args"), list)
                       and (isinstance(r.get("summary"), dict) or isinstance(r.get("restart"), str))
                       for r in data["cases"].values()):
        raise StudyError(f"option {option}: {path} is not a study archive (format {FORMAT}); "
                         "give a file written by `Study archive`")
    return data["cases"]


def attempts_of(folder):
    case = case_runner.read_json(os.path.join(folder, "case.json")) or {}
    return [{k: a.get(k) for k in ("started", "resumed", "seconds", "exit")}
            for a in case.get("attempts", []) if isinstance(a, dict)]


def folder_records(study_json, path, with_restarts):
    """{name: record} of the cases finished in the study folder with the study's own arguments and,
    with_restarts, of those stopped with a restart file (copied into the archive's restart folder)."""
    records = {}
    for entry in study_json["cases"]:
        folder = case_runner.case_dir(study_json["out"], entry["name"])
        current, changed = case_runner.state(folder, entry["args"])
        if changed:
            continue
        record = {"factors": entry["factors"], "args": entry["args"], "attempts": attempts_of(folder)}
        restart = os.path.join(folder, "run.restart")
        if current == "finished":
            summary = case_runner.read_json(os.path.join(folder, "summary.json"))
            records[entry["name"]] = dict(record, summary=replace_prefix(summary, study_json["out"], STUDY_FOLDER))
        elif with_restarts and current in ("failed", "unfinished") and os.path.isfile(restart):
            os.makedirs(restart_folder(path), exist_ok=True)
            for name in RESUME_FILES:
                if os.path.isfile(os.path.join(folder, name)):
                    copy_atomically(os.path.join(folder, name), kept_file(path, entry["name"], name))
            records[entry["name"]] = dict(record, restart=os.path.basename(kept_file(path, entry["name"], "run.restart")))
    return records


def write(study_json, path, with_restarts=False):
    """Adds the study folder's finished cases (and, with_restarts, its stopped ones) to the archive at
    path: a case already there is replaced by the folder's, except that a stopped case does not
    replace a finished one. Returns (finished cases added or replaced, stopped ones, cases in the
    archive)."""
    cases = read(path, "--to") if os.path.exists(path) else {}
    new = {name: record for name, record in folder_records(study_json, path, with_restarts).items()
           if "summary" in record or "summary" not in cases.get(name, {})}
    cases.update(new)
    for case, record in cases.items():  # a finished case needs its restart no more
        for name in RESUME_FILES:
            if "summary" in record and os.path.exists(kept_file(path, case, name)):
                os.remove(kept_file(path, case, name))
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    case_runner.write_json(path, {"format": FORMAT, "study": study_json["name"], "cases": dict(sorted(cases.items()))},
                           sort_keys=True)
    return sum("summary" in r for r in new.values()), sum("summary" not in r for r in new.values()), len(cases)


def restore(study_json, path):
    """Puts the archived cases into the study folder where its case is not finished already (a stopped
    case only where the folder has no restart file of its own); a case archived with other arguments
    than the study's is left out. Returns (restored, left out)."""
    cases = read(path, "--from-archive")
    restored, other = 0, []
    for entry in study_json["cases"]:
        record = cases.get(entry["name"])
        if record is None:
            continue
        if record["args"] != entry["args"]:
            other.append(entry["name"])
            continue
        folder = case_runner.case_dir(study_json["out"], entry["name"])
        current = case_runner.state(folder, entry["args"])[0]
        stopped = "summary" not in record
        if current == "finished" or (stopped and os.path.isfile(os.path.join(folder, "run.restart"))):
            continue
        restart = kept_file(path, entry["name"], "run.restart")
        if stopped and not os.path.isfile(restart):
            raise StudyError(f"option --from-archive: case {entry['name']}: its restart file {restart} is missing")
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        case = {k: entry[k] for k in ("index", "name", "driver", "factors", "args")}
        if stopped:  # unfinished, with the files a rerun resumes from
            for name in RESUME_FILES:
                if os.path.isfile(kept_file(path, entry["name"], name)):
                    shutil.copyfile(kept_file(path, entry["name"], name), os.path.join(folder, name))
        else:
            case_runner.write_json(os.path.join(folder, "summary.json"),
                                   replace_prefix(record["summary"], STUDY_FOLDER, study_json["out"]))
        case_runner.write_json(os.path.join(folder, "case.json"),
                               dict(case, attempts=record.get("attempts", []), restored_from=os.path.abspath(path)))
        restored += 1
    print(f"study: {restored} case(s) restored from {path}"
          + (f"; {len(other)} archived with other options left out (first: {other[0]})" if other else ""))
    return restored, len(other)
