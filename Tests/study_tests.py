#!/usr/bin/python3
"""Tests of the Study tool (Study/) that need no real simulation: the expansion of the
paper's Table 2, the study file's errors, local runs of a fake driver (failures, a killed case
resumed from its restart file or rerun without one, changed options), collection and the fit.
usage: study_tests.py SOURCE_DIR BUILD_DIR"""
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
import slurm_backend  # noqa: E402
import study_file  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver_process import find_driver  # noqa: E402

STUDY = [sys.executable, os.path.join(SOURCE, "Study", "study.py")]
FAKE = os.path.join(SOURCE, "Tests", "study_fake_driver.py")
TABLE2 = {"tool": ["blade", "roller"], "mu-s": ["0.5", "0.4", "0.3", "0.25", "0.2", "0.1", "0.05"],
          "mu-r": ["0.4", "0.3", "0.2", "0.1", "0.05", "0.005"], "bond-number": ["0", "4", "15"],
          "tool-speed": ["0.01", "0.05", "0.1"]}


def read_text(path):
    with open(path) as f:
        return f.read()


def load_json(path):
    with open(path) as f:
        return json.load(f)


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


class Table2Expansion(Folder):
    def test_paper_preset_gives_756_distinct_cases_with_distinct_folders(self):
        s = study_file.load(study_file.preset_path("paper"))
        self.assertEqual(len(s.cases), 756)
        self.assertEqual(s.factors, TABLE2)
        self.assertEqual(len({c.name for c in s.cases}), 756)
        self.assertEqual(len({tuple(sorted(c.factors.items())) for c in s.cases}), 756)
        self.assertEqual(len({(c.driver, tuple(sorted(c.options.items()))) for c in s.cases}), 756)
        for factor, levels in TABLE2.items():
            for level in levels:
                self.assertEqual(sum(c.factors[factor] == level for c in s.cases), 756 // len(levels))
        by_name = {c.name: c for c in s.cases}
        case = by_name["blade_mu-s0.5_mu-r0.1_bond-number4_tool-speed0.01"]
        self.assertEqual(case.driver, "BladeSpreading")
        self.assertEqual(case.options, {"preset": "paper", "threads": "1", "mu-s": "0.5", "mu-r": "0.1",
                                        "bond-number": "4", "tool-speed": "0.01"})
        self.assertEqual(by_name["roller_mu-s0.05_mu-r0.005_bond-number15_tool-speed0.1"].driver, "RollerSpreading")

    def test_dry_run_of_the_paper_preset_with_the_built_drivers(self):
        result = study(["--preset", "paper", "--dry-run", "--out", self.dir])
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.splitlines()
        self.assertTrue(lines[-1].startswith("756 cases of study paper"), lines[-1])
        self.assertEqual(len(lines), 1 + 756 + 1)
        self.assertEqual(sum("RollerSpreading" in line for line in lines), 378)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "cases")), "a dry run must not create cases")

    def test_subset_of_the_paper_study(self):
        s = study_file.load(study_file.preset_path("paper"), ["preset=small"],
                            ["tool=blade tool-speed=0.1 bond-number=0|4"])
        self.assertEqual(len(s.cases), 7 * 6 * 2)
        self.assertTrue(all(c.options["preset"] == "small" and c.tool == "blade" for c in s.cases))


class StudyFileErrors(Folder):
    def expect_error(self, args, *words):
        result = study(args + ["--out", self.dir, "--dry-run"])
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        for word in words:
            self.assertIn(word, result.stderr)

    def test_bad_inputs_exit_with_2_and_name_the_problem(self):
        self.expect_error([self.fake_study("mu-x = 0.1, 0.2")], "'mu-x'", "not an option")
        self.expect_error([self.fake_study("not-an-option = 1")], "'not-an-option'")
        self.expect_error([self.fake_study("mu-s = 0.1, 0.10")], "mu-s", "given twice")
        self.expect_error([self.fake_study("mu-s = 0.1,")], "mu-s", "empty level")
        self.expect_error([self.fake_study("force = 4")], "'force'", "switch")
        self.expect_error([self.fake_study("out = a, b")], "'out'", "set by the study tool")
        self.expect_error([self.fake_study("mu-s = 1", extra="[extra]\na = 1\n")], "[extra]")
        self.expect_error([self.fake_study("mu-s = 1, 2"), "--select", "mu-r=1"], "--select", "'mu-r' is not a factor")
        self.expect_error([self.fake_study("mu-s = 1, 2"), "--select", "mu-s=3"], "mu-s=3 is not a level")
        self.expect_error([self.fake_study("mu-s = 1, 2"), "--set", "mu-s=3"], "--set", "is a factor")
        self.expect_error([self.fake_study("mu-s = 1, 2"), "--jobs", "0"], "--jobs")
        self.expect_error([self.fake_study("mu-s = 1, 2"), "--jobs", "x"], "--jobs")
        self.expect_error(["--preset", "nonesuch"], "--preset", "paper")
        self.expect_error([self.write("t.ini", "[study]\n[factors]\nmu-s = 1\n")], "no driver")
        self.expect_error([self.write("t.ini", "[factors]\ntool = blade, drill\n")], "drill")
        self.expect_error([os.path.join(self.dir, "missing.ini")], "missing.ini")

    def test_list_select_and_exclude(self):
        s = study_file.load(self.fake_study("mu-s = 0.1, 0.2, 0.3\nmu-r = 0.01, 0.02",
                                            extra="[cases]\nselect = mu-s=0.1|0.3\nexclude = mu-s=0.3 mu-r=0.02\n"))
        self.assertEqual([c.name for c in s.cases], ["mu-s0.1_mu-r0.01", "mu-s0.1_mu-r0.02", "mu-s0.3_mu-r0.01"])
        s = study_file.load(self.fake_study("mu-s = 0.1", extra="[cases]\nlist =\n  mu-r=0.2\n  mu-r=0.3 seed=2\n"))
        self.assertEqual([c.name for c in s.cases], ["mu-r0.2_mu-s0.1", "mu-r0.3_seed2_mu-s0.1"])
        self.assertEqual(s.cases[1].options, {"steps": "2", "step-seconds": "0.02", "mu-r": "0.3", "seed": "2",
                                              "mu-s": "0.1"})
        self.expect_error([self.fake_study("cv = 0.1, 0.2")], "'cv'", "column")
        self.expect_error([self.fake_study("mu-s = 0.1", extra="[cases]\nlist = mu-s=0.2\n")], "also in [factors]")


class LocalRuns(Folder):
    def test_a_failing_case_is_recorded_and_does_not_stop_the_others(self):
        out = os.path.join(self.dir, "out")
        path = self.fake_study("mu-s = 0.1, 0.2\nfail = 0, 3")
        result = study([path, "--out", out, "--jobs", "2"])
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        rows = {r["case"]: r for r in self.read_csv(out)}
        self.assertEqual(sorted(r["status"] for r in rows.values()), ["failed", "failed", "finished", "finished"])
        failure = read_text(os.path.join(out, "cases", "mu-s0.2_fail3", "failure.txt"))
        self.assertIn("reason: exit code 3", failure)
        self.assertIn("failing on purpose with code 3", failure)
        self.assertIn("exit code 3; last stderr: Fake: error: failing on purpose", rows["mu-s0.2_fail3"]["reason"])
        self.assertAlmostEqual(float(rows["mu-s0.1_fail0"]["mass_fraction"]), 0.6 / 1.6, places=15)
        self.assertIn("2/4 finished, 2 failed", result.stdout)
        again = study([path, "--out", out, "--jobs", "2", "--no-collect"])
        self.assertEqual(again.returncode, 1)
        self.assertIn("2 of 4 cases finished before", again.stdout)
        attempts = load_json(os.path.join(out, "cases", "mu-s0.2_fail3", "case.json"))["attempts"]
        self.assertEqual(len(attempts), 2)
        done = load_json(os.path.join(out, "cases", "mu-s0.1_fail0", "case.json"))["attempts"]
        self.assertEqual(len(done), 1, "a finished case must not be rerun")

    def kill_one_case_and_rerun(self, env):
        """Starts a 2-case study, kills case 0's driver with SIGKILL half-way, reruns; returns (folder, log)."""
        out, log = os.path.join(self.dir, "out"), os.path.join(self.dir, "argv.log")
        path = self.fake_study("mu-s = 0.1, 0.2", fixed="steps = 40\nstep-seconds = 0.05\n")
        env = dict(env, FAKE_LOG=log)
        first = subprocess.Popen(STUDY + [path, "--out", out, "--jobs", "2"], stdout=subprocess.PIPE, text=True,
                                 env=dict(os.environ, DPM_BUILD_DIR=BUILD, **env))
        folder = os.path.join(out, "cases", "mu-s0.1")
        pid = wait_for_driver(folder)
        time.sleep(1.0)  # 20 of 40 steps
        os.kill(pid, signal.SIGKILL)
        stdout, _ = first.communicate(timeout=60)
        self.assertEqual(first.returncode, 1, stdout)
        self.assertIn("killed by signal 9 (SIGKILL)", read_text(os.path.join(folder, "failure.txt")))
        self.assertFalse(os.path.exists(os.path.join(folder, "summary.json")))
        again = study([path, "--out", out, "--jobs", "2"], env=env, timeout=60)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("1 of 2 cases finished before", again.stdout)
        self.assertEqual([r["status"] for r in self.read_csv(out)], ["finished", "finished"])
        return folder, log

    def test_a_killed_case_resumes_from_its_restart_file(self):
        folder, log = self.kill_one_case_and_rerun({})
        record = load_json(os.path.join(folder, "case.json"))
        self.assertEqual([a["resumed"] for a in record["attempts"]], [False, True])
        self.assertEqual(record["command"][-2], "--restart")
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

    def test_without_restart_support_a_killed_case_reruns_from_scratch(self):
        folder, log = self.kill_one_case_and_rerun({"FAKE_NO_RESTART": "1"})
        record = load_json(os.path.join(folder, "case.json"))
        self.assertEqual([a["resumed"] for a in record["attempts"]], [False, False])
        self.assertNotIn("--restart", record["command"])
        self.assertEqual(load_json(os.path.join(folder, "summary.json"))["steps_here"], 40)

    def test_changed_options_are_refused_unless_replaced(self):
        out = os.path.join(self.dir, "out")
        path = self.fake_study("mu-s = 0.1, 0.2")
        self.assertEqual(study([path, "--out", out, "--no-collect"]).returncode, 0)
        changed = study([path, "--out", out, "--set", "seed=7"])
        self.assertEqual(changed.returncode, 2)
        self.assertIn("--replace", changed.stderr)
        replaced = study([path, "--out", out, "--set", "seed=7", "--replace"])
        self.assertEqual(replaced.returncode, 0, replaced.stderr)
        summary = load_json(os.path.join(out, "cases", "mu-s0.1", "summary.json"))
        self.assertEqual(summary["parameters"]["seed"], 7)


class Collection(Folder):
    def test_tables_figures_and_missing_cv(self):
        out = os.path.join(self.dir, "out")
        path = self.fake_study("mu-s = 0.05, 0.1, 0.2, 0.4\nmu-r = 0.005, 0.2\nset-cv = 0, -1")
        result = study([path, "--out", out, "--jobs", "2"])
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = self.read_csv(out)
        self.assertEqual(len(rows), 16)
        missing = [r for r in rows if r["case"].endswith("set-cv-1")]
        self.assertEqual(len(missing), 8)
        self.assertTrue(all(r["cv"] == "" for r in missing))
        self.assertTrue(all(float(r["cv"]) > 0 for r in rows if r["case"].endswith("set-cv0")))
        import h5py
        import numpy as np
        with h5py.File(os.path.join(out, "results.h5")) as f:
            names = [n.decode() if isinstance(n, bytes) else n for n in f["cases/case"][:]]
            self.assertEqual(names, [r["case"] for r in rows])
            mf = f["cases/mass_fraction"][:]
            self.assertTrue(np.array_equal(mf, [float(r["mass_fraction"]) for r in rows]))
            cv = f["cases/cv"][:]
            self.assertEqual(int(np.isnan(cv).sum()), 8)
            self.assertEqual(f["cases/retained_fraction_by_class"].shape, (16, 3))
            self.assertEqual(list(f["size_class_edges"][:]), [1.2e-05, 3e-05, 5e-05, 7.9e-05])
            self.assertEqual(list(f["parameters/mu-s"][:4]), [0.05, 0.05, 0.05, 0.05])
        self.assertIn("retained_12-30um", rows[0])
        self.assertEqual([float(r["energy_balance_error"]) for r in rows[:2]], [1e-6 * 0.05] * 2)
        fits = load_json(os.path.join(out, "figures", "fits.json"))
        (fit,) = fits.values()  # by Analysis/plot.py: the fake's cv follows the blade's master curve exactly
        self.assertAlmostEqual(fit["d2"], 20.5, delta=0.01, msg=fit["method"])
        self.assertAlmostEqual(fit["p2"], 3.0, delta=0.001, msg=fit["method"])
        self.assertEqual(fit["n"], 8)
        for name in ("mf_maps_all.png", "cv_mf.png", "retained_psd_all.png"):
            self.assertGreater(os.path.getsize(os.path.join(out, "figures", name)), 10000, name)


class SlurmScript(Folder):
    def test_without_sbatch_the_submission_fails_with_1(self):
        empty = os.path.join(self.dir, "bin")
        os.makedirs(empty)
        result = study([self.fake_study("mu-s = 1, 2"), "--out", os.path.join(self.dir, "out"), "--scheduler", "slurm"],
                       env={"PATH": empty})
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("sbatch not found", result.stderr)
        wait = study([self.fake_study("mu-s = 1, 2"), "--out", os.path.join(self.dir, "out"), "--wait"])
        self.assertEqual(wait.returncode, 2)
        self.assertIn("--wait", wait.stderr)

    def test_array_spec_and_job_script(self):
        self.assertEqual(slurm_backend.array_spec([0, 1, 2, 3]), "0-3")
        self.assertEqual(slurm_backend.array_spec([0, 1, 2, 5, 7, 8], 4), "0-2,5,7-8%4")
        script = slurm_backend.job_script({"name": "s", "out": "/o", "fixed": {"threads": "2"}}, "/o/c.json",
                                          list(range(756)), None, ["--time=1:00:00"])
        self.assertIn("#SBATCH --array=0-755\n", script)
        self.assertIn("#SBATCH --cpus-per-task=2\n", script)
        self.assertIn("#SBATCH --time=1:00:00\n", script)
        self.assertIn('--run-case "$SLURM_ARRAY_TASK_ID" --cases /o/c.json', script)


def wait_for_driver(folder, timeout=30.0):
    """The pid of the driver process writing into folder (found in /proc)."""
    pid = find_driver(folder, timeout)
    if pid is None:
        raise AssertionError(f"no driver started for {folder}")
    return pid


if __name__ == "__main__":
    unittest.main(verbosity=2)
