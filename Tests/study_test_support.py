"""What the Study tool's tests share: the source and build folders (the first two arguments of the
test script, taken off sys.argv), the Study command and the fake driver, and a test case class
with a scratch folder."""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

SOURCE, BUILD = (os.path.abspath(a) for a in sys.argv[1:3])
sys.argv[1:3] = []
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(SOURCE, "Study"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver_process import find_driver  # noqa: E402

STUDY = [sys.executable, os.path.join(SOURCE, "Study", "study.py")]
FAKE = os.path.join(SOURCE, "Tests", "study_fake_driver.py")


def read_text(path):
    with open(path) as f:
        return f.read()


def load_json(path):
    with open(path) as f:
        return json.load(f)


def read_calls(log):
    """The argument lists the fake driver logged (FAKE_LOG), one JSON list a line."""
    with open(log) as f:
        return [json.loads(line) for line in f]


def study(args, env=None, **kw):
    return subprocess.run(STUDY + args, capture_output=True, text=True, env=dict(os.environ, DPM_BUILD_DIR=BUILD,
                          **(env or {})), **kw)


class Folder(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="study-test-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def fake_study(self, factors, fixed="steps = 2\nstep-seconds = 0.02\n", extra=""):
        return self.write("fake.ini", f"[study]\nname = fake\ndriver = {FAKE}\n[fixed]\n{fixed}[factors]\n{factors}\n"
                          + extra)

    def read_csv(self, out):
        with open(os.path.join(out, "results.csv")) as f:
            return list(csv.DictReader(f))

    def assert_resumed_as_if_never_stopped(self, folder):
        """The fake case in folder was stopped half-way and resumed: its summary is that of one run
        without a stop (timings and the output folder aside). Returns its case.json."""
        record = load_json(os.path.join(folder, "case.json"))
        self.assertEqual([a["resumed"] for a in record["attempts"]], [False, True])
        summary = load_json(os.path.join(folder, "summary.json"))
        self.assertTrue(0 < summary["steps_here"] < 40, summary["steps_here"])
        reference = os.path.join(self.dir, "reference")
        subprocess.run([FAKE, "--out", reference] + record["args"], check=True)
        expected = load_json(os.path.join(reference, "summary.json"))
        for s in (summary, expected):
            for key in ("wall_seconds", "steps_here"):
                s.pop(key)
            s["parameters"].pop("out")
        self.assertEqual(summary, expected)
        return record

    def kill_case_half_way(self, path, out, args=(), env=None):
        """Runs the fake study at path (cases of 40 steps of 0.05 s) into out and kills case mu-s0.1's
        driver with SIGKILL after about 20 steps; returns the Study's (exit code, stdout)."""
        first = subprocess.Popen(STUDY + [path, "--out", out] + list(args), stdout=subprocess.PIPE, text=True,
                                 env=dict(os.environ, DPM_BUILD_DIR=BUILD, **(env or {})))
        pid = wait_for_driver(os.path.join(out, "cases", "mu-s0.1"))
        time.sleep(1.0)  # 20 of 40 steps
        os.kill(pid, signal.SIGKILL)
        stdout, _ = first.communicate(timeout=60)
        return first.returncode, stdout


def wait_for_driver(folder, timeout=30.0):
    """The pid of the driver process writing into folder (found in /proc)."""
    pid = find_driver(folder, timeout)
    if pid is None:
        raise AssertionError(f"no driver started for {folder}")
    return pid
