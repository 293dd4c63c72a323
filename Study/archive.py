"""The finished cases of a study in one small JSON file, to commit beside the code or carry to another
machine, and back into a study folder: a later run skips them, collect counts them.

An archive holds, per case name, what was run (the driver's arguments and factors), how long each
attempt took, and the case's summary.json: all that collect reads. Paths into the study folder are
kept as $STUDY/..., and become the folder it is restored into. Run files (run.h5, restarts)
stay out. `Study archive --out DIR --to FILE` writes it (adding to a FILE that exists);
`--from-archive FILE` on a run or on collect puts its cases into the study folder first.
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


def read(path, option):
    """The archive at path as {name: record}; a StudyError naming the option if it is not one."""
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise StudyError(f"option {option}: cannot read {path}: {e.strerror}")
    except ValueError:
        raise StudyError(f"option {option}: {path} is not JSON; give a file written by `Study archive`")
    if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("cases"), dict) \
            or not all(isinstance(r, dict) and isinstance(r.get("args"), list) and isinstance(r.get("summary"), dict)
                       for r in data["cases"].values()):
        raise StudyError(f"option {option}: {path} is not a study archive (format {FORMAT}); "
                         "give a file written by `Study archive`")
    return data["cases"]


def finished_records(study_json):
    """{name: record} of the cases finished in the study folder with the study's own arguments."""
    records = {}
    for entry in study_json["cases"]:
        folder = case_runner.case_dir(study_json["out"], entry["name"])
        if case_runner.state(folder, entry["args"]) != ("finished", False):
            continue
        case = case_runner.read_json(os.path.join(folder, "case.json")) or {}
        attempts = [{k: a.get(k) for k in ("started", "resumed", "seconds", "exit")}
                    for a in case.get("attempts", []) if isinstance(a, dict)]
        records[entry["name"]] = {"factors": entry["factors"], "args": entry["args"], "attempts": attempts,
                                  "summary": replace_prefix(case_runner.read_json(os.path.join(folder, "summary.json")),
                                                            study_json["out"], STUDY_FOLDER)}
    return records


def write(study_json, path):
    """Adds the study folder's finished cases to the archive at path (a case already there is
    replaced by the folder's); returns (cases added or replaced, cases in the archive)."""
    cases = read(path, "--to") if os.path.exists(path) else {}
    new = finished_records(study_json)
    cases.update(new)
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"format": FORMAT, "study": study_json["name"], "cases": dict(sorted(cases.items()))}, f,
                  indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)
    return len(new), len(cases)


def restore(study_json, path):
    """Puts the archived cases into the study folder where its case is not finished already; a case
    archived with other arguments than the study's is left out. Returns (restored, left out)."""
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
        if case_runner.state(folder, entry["args"])[0] == "finished":
            continue
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        case = {k: entry[k] for k in ("index", "name", "driver", "factors", "args")}
        case_runner.write_json(os.path.join(folder, "summary.json"),
                               replace_prefix(record["summary"], STUDY_FOLDER, study_json["out"]))
        case_runner.write_json(os.path.join(folder, "case.json"),
                               dict(case, attempts=record.get("attempts", []), restored_from=os.path.abspath(path)))
        restored += 1
    print(f"study: {restored} case(s) restored from {path}"
          + (f"; {len(other)} archived with other options left out (first: {other[0]})" if other else ""))
    return restored, len(other)
