"""Finds a driver executable, reads its options from `DRIVER --help` and has it check a case's
options with `DRIVER --check` (which validates every option and the scene's set-up, writing nothing)."""
import concurrent.futures
import glob
import os
import re
import shutil
import subprocess

from case_runner import die_with
from study_file import StudyError

HERE = os.path.dirname(os.path.abspath(__file__))
# An option line of Boost's help: '  --seed arg (=1)   ...', '  --force  ...', '  -h [ --help ]  ...'
# (continuation lines are indented far more, and may mention --other-option)
HELP_OPTION = re.compile(r"^ {1,4}(?:-\w \[ )?--([A-Za-z0-9][A-Za-z0-9_-]*)(?: \])?( arg)?")


def build_dir():
    """The build tree: $DPM_BUILD_DIR (set by build/Study/Study), else <checkout>/build."""
    return os.environ.get("DPM_BUILD_DIR") or os.path.normpath(os.path.join(HERE, "..", "build"))


def find_driver(driver, study_dir):
    """A path (relative to the study file's folder or the working folder), or a name looked up in the
    build tree's Drivers/*/ and then on PATH. Returns an absolute path or None."""
    if os.sep in driver:
        for base in (study_dir, os.getcwd()):
            path = os.path.abspath(os.path.join(base, driver))
            if os.path.isfile(path) and os.access(path, os.X_OK):
                return path
        return None
    for path in sorted(glob.glob(os.path.join(build_dir(), "Drivers", "*", driver))):
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    found = shutil.which(driver)
    return os.path.abspath(found) if found else None


class DriverInfo:
    """What `DRIVER --help` says: option names, which take no value (flags), --restart support."""

    def __init__(self, path):
        self.path = path
        try:
            result = subprocess.run([path, "--help"], capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as e:
            raise StudyError(f"driver {path}: --help failed: {e}")
        if result.returncode != 0:
            raise StudyError(f"driver {path}: --help exited with code {result.returncode}: {result.stderr.strip()}")
        self.options, self.flags = set(), set()
        for line in result.stdout.splitlines():
            m = HELP_OPTION.match(line)
            if m:
                self.options.add(m.group(1))
                if not m.group(2):
                    self.flags.add(m.group(1))
        self.supports_restart = "--restart" in result.stdout
        self.supports_check = "check" in self.flags

    def arguments(self, options, where):
        """Driver arguments for option -> value strings; flags (--force) take true/false."""
        args = []
        for key, value in options.items():
            if key not in self.options:
                raise StudyError(f"{where}: option '{key}' is not an option of {os.path.basename(self.path)} "
                                 f"(see {self.path} --help)")
            if key in self.flags:
                if value.lower() not in ("true", "false", "yes", "no", "1", "0"):
                    raise StudyError(f"{where}: option '{key}' is a switch; give true or false, not '{value}'")
                if value.lower() in ("true", "yes", "1"):
                    args.append("--" + key)
            else:
                args += ["--" + key, value]
        return args

    def check(self, args):
        """(exit code, stderr) of `DRIVER --check --quiet ARGS`: 0 valid, 2 refused (stderr says why); the
        code is None when the driver could not be run or took over 2 minutes."""
        try:
            result = subprocess.run([self.path, "--check", "--quiet"] + args, capture_output=True, text=True,
                                    errors="replace", stdin=subprocess.DEVNULL, timeout=120,
                                    preexec_fn=die_with(os.getpid()))
        except (OSError, subprocess.TimeoutExpired) as e:
            return None, str(e)
        return result.returncode, result.stderr.strip()


def run_checks(checks, jobs=None):
    """checks: (DriverInfo, args) pairs; runs them in parallel (jobs at once, default one per core) and
    returns their (exit code, stderr) in the same order. Identical pairs run once."""
    distinct = list(dict.fromkeys((info.path, tuple(args)) for info, args in checks))
    infos = {info.path: info for info, _ in checks}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 2) as pool:
        results = dict(zip(distinct, pool.map(lambda key: infos[key[0]].check(list(key[1])), distinct)))
    return [results[(info.path, tuple(args))] for info, args in checks]
