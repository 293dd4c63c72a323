#!/usr/bin/python3
"""Tests of the Study tool (Study/) that need no real simulation: the expansion of the
paper's Table 2, the study file's errors (malformed or binary files, names leaving the output
folder), the drivers' --check of every level before anything runs, local runs of a fake driver
(failures, a killed case resumed from its restart file or rerun without one, changed options, the
Study itself killed: its workers and drivers die with it), collection and the fit.
usage: study_tests.py SOURCE_DIR BUILD_DIR"""
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_test_support import (BUILD, FAKE, STUDY, Folder, load_json, read_calls, read_text,  # noqa: E402
                                study, wait_for_driver)
import slurm_backend  # noqa: E402  (Study/, on the path since study_test_support)
import study_file  # noqa: E402
from driver_process import command_lines  # noqa: E402

TABLE2 = {"tool": ["blade", "roller"], "mu-s": ["0.5", "0.4", "0.3", "0.25", "0.2", "0.1", "0.05"],
          "mu-r": ["0.4", "0.3", "0.2", "0.1", "0.05", "0.005"], "bond-number": ["0", "4", "15"],
          "tool-speed": ["0.01", "0.05", "0.1"]}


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
        start = time.monotonic()
        result = study(["--preset", "paper", "--dry-run", "--out", self.dir])
        seconds = time.monotonic() - start
        self.assertEqual(result.returncode, 0, result.stderr)
        # the drivers check one case per level of each factor (14, about 1 s); all 756 would take 80 s
        self.assertLess(seconds, 30.0, "the driver checks of a dry run take too long")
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
        folder = os.path.join(out, "cases", "mu-s0.1")
        code, stdout = self.kill_case_half_way(path, out, ["--jobs", "2"], env)
        self.assertEqual(code, 1, stdout)
        self.assertIn("killed by signal 9 (SIGKILL)", read_text(os.path.join(folder, "failure.txt")))
        self.assertFalse(os.path.exists(os.path.join(folder, "summary.json")))
        again = study([path, "--out", out, "--jobs", "2"], env=env, timeout=60)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("1 of 2 cases finished before", again.stdout)
        self.assertEqual([r["status"] for r in self.read_csv(out)], ["finished", "finished"])
        return folder, log

    def test_a_killed_case_resumes_from_its_restart_file(self):
        folder, log = self.kill_one_case_and_rerun({})
        record = self.assert_resumed_as_if_never_stopped(folder)
        self.assertEqual(record["command"][-2], "--restart")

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


class DriverChecks(Folder):
    """Every case's options are validated by its driver (`DRIVER --check`) at expansion: a level the
    driver refuses stops the study before any case runs, naming the case and the factor and quoting
    the driver's message."""

    def refused(self, path, *words, env=None, args=()):
        out = os.path.join(self.dir, "out")
        log = os.path.join(self.dir, "argv.log")
        if os.path.exists(log):
            os.remove(log)
        result = study([path, "--out", out, *args], env=dict(env or {}, FAKE_LOG=log))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        for word in words:
            self.assertIn(word, result.stderr)
        self.assertFalse(os.path.exists(out), "a refused study must create no folder")
        calls = read_calls(log) if os.path.exists(log) else []
        self.assertEqual([c for c in calls if "--help" not in c and "--check" not in c], [],
                         "only --help and --check may run before the study is accepted")
        return result, [c for c in calls if "--check" in c]

    def test_a_level_out_of_the_drivers_range_is_refused_before_anything_runs(self):
        result, checks = self.refused(self.fake_study("mu-s = 0.1, 20\nmu-r = 0.1, 0.2"), "case mu-s20_mu-r0.1",
                                      "factor mu-s = 20 is refused by study_fake_driver.py",
                                      '"Fake: error: option --mu-s: 20 is out of range; allowed: 0 <= mu-s <= 10"')
        self.assertEqual(len(checks), 4, "a small study: every case checked")

    def test_a_fixed_option_that_is_not_a_number_is_refused(self):
        self.refused(self.fake_study("mu-s = 0.1, 0.2", fixed="time-max = abc\n"), "case mu-s0.1",
                     "fixed option time-max = abc is refused", "'abc' is not a number")
        self.refused(self.fake_study("mu-s = 0.1, 0.2"), "option time-max = 0 is refused", args=["--set", "time-max=0"])

    def test_a_large_study_checks_one_case_per_level_unless_check_all(self):
        mu_s = ", ".join(f"0.{i}" for i in range(1, 10))
        path = self.fake_study(f"mu-s = {mu_s}\nmu-r = 0.1, 0.2, 0.3, 0.4, 11")  # 45 cases
        result, checks = self.refused(path, "factor mu-r = 11 is refused", "allowed: 0 <= mu-r <= 10")
        self.assertLessEqual(len(checks), 9, f"{len(checks)} checks: expected one per level of mu-s")
        result, checks = self.refused(path, "factor mu-r = 11 is refused", args=["--check-all"])
        self.assertEqual(len(checks), 45)
        log = os.path.join(self.dir, "argv.log")
        os.remove(log)
        ok = study([self.fake_study(f"mu-s = {mu_s}\nmu-r = 0.1, 0.2, 0.3, 0.4, 1"), "--out", self.dir, "--dry-run"],
                   env={"FAKE_LOG": log})
        self.assertEqual(ok.returncode, 0, ok.stderr)
        checked = [c for c in read_calls(log) if "--check" in c]
        levels = {(c[i], c[i + 1]) for c in checked for i in range(len(c) - 1) if c[i] in ("--mu-s", "--mu-r")}
        self.assertEqual(len(levels), 9 + 5, f"every level of each factor checked: {sorted(levels)}")

    def test_the_real_drivers_refuse_with_their_own_message(self):
        for factor, message in (("mu-s = 0.1, 20", "factor mu-s = 20 is refused by BladeSpreading: "
                                 '"BladeSpreading: error: option --mu-s: 20 is out of range'),
                                ("time-max = 0.1, abc", "factor time-max = abc is refused by BladeSpreading")):
            path = self.write("real.ini", f"[study]\nname = real\ndriver = BladeSpreading\n[factors]\n{factor}\n")
            self.refused(path, message)
        result = study(["--preset", "tiny", "--set", "time-max=abc", "--out", os.path.join(self.dir, "out")])
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("fixed option time-max = abc is refused by BladeSpreading", result.stderr)
        self.assertIn("'--time-max' is invalid", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "out")))


class StudyNames(Folder):
    def test_a_name_leaving_the_output_folder_is_refused(self):
        work = os.path.join(self.dir, "work")
        os.makedirs(work)
        for name in ("../../escaped", os.path.join(self.dir, "absolute"), "..", ".", "a/b", ".hidden"):
            path = self.write("named.ini", f"[study]\nname = {name}\ndriver = {FAKE}\n[factors]\nsteps = 1, 2\n")
            result = study([path, "--no-collect"], cwd=work)
            self.assertEqual(result.returncode, 2, f"name = {name}: {result.stdout}{result.stderr}")
            self.assertIn(f"[study] name = {name!r}: not allowed", result.stderr)
            self.assertEqual(sorted(os.listdir(self.dir)), ["named.ini", "work"], f"name = {name}")
            self.assertEqual(os.listdir(work), [], f"name = {name}")
        path = self.write("tool.ini", f"[study]\nname = t\n[factors]\ntool = ..\n[tools]\n.. = {FAKE}\n")
        result = study([path, "--out", os.path.join(work, "out")])
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("folder name '..'", result.stderr)
        ok = self.write("my study_1.ini", f"[study]\ndriver = {FAKE}\n[factors]\nsteps = 1, 2\n")
        result = study([ok, "--dry-run"], cwd=work)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("of study my-study_1 in " + os.path.join(work, "out", "study", "my-study_1"), result.stdout)


class MalformedStudyFiles(Folder):
    """A study file that is binary, not UTF-8, truncated or otherwise not INI: exit 2 and a message
    naming the file, never a traceback."""

    def expect_message(self, args, *words):
        result = study(args + ["--out", os.path.join(self.dir, "out"), "--dry-run"])
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertTrue(result.stderr.startswith("Study: error: "), result.stderr)
        for word in words:
            self.assertIn(word, result.stderr)

    def write_bytes(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def test_binary_and_malformed_files_get_a_message(self):
        rng = random.Random(3)
        noise = bytes(rng.randrange(256) for _ in range(4000))
        self.expect_message([self.write_bytes("random.ini", noise)], "random.ini", "binary file")
        high = bytes(rng.randrange(128, 256) for _ in range(4000))  # no NUL, not UTF-8
        self.expect_message([self.write_bytes("high.ini", high)], "high.ini", "not UTF-8")
        text = f"[study]\nname = u\ndriver = {FAKE}\n[factors]\nmu-s = 0.1, 0.2\n"
        self.expect_message([self.write_bytes("utf16.ini", text.encode("utf-16"))], "utf16.ini", "UTF-16")
        self.expect_message([self.write_bytes("latin1.ini", "[study]\nname = caf\xe9\n".encode("latin-1"))],
                            "latin1.ini", "not UTF-8", "line 2")
        for cut in (5, 12, len(text) - 9):  # '[study]\nname', a half section header, 'mu-s = 0.'
            self.expect_message([self.write_bytes("truncated.ini", text[:cut].encode())], "truncated.ini")
        self.expect_message([self.write_bytes("nosection.ini", b"name = x\n")], "outside a section")
        self.expect_message([self.write_bytes("header.ini", b"[stu")], "'[stu'", "outside a section")
        self.expect_message([self.write_bytes("noequals.ini", b"[study]\nname = x\ndriver\n")], "line 3",
                            "'driver'")
        self.expect_message([self.write_bytes("twice.ini", b"[study]\nname = a\nname = b\n")], "name")
        self.expect_message([self.dir], self.dir)
        self.write_bytes("utf8bom.ini", b"\xef\xbb\xbf" + text.encode())  # a BOM is fine
        result = study([os.path.join(self.dir, "utf8bom.ini"), "--out", os.path.join(self.dir, "out"), "--dry-run"])
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_mutated_study_files_raise_only_study_errors(self):
        seeds = [read_text(study_file.preset_path(n)) for n in ("paper", "demo", "tiny")]
        seeds.append(read_text(self.fake_study("mu-s = 0.1, 0.2\nmu-r = 1, 2", extra="[cases]\nlist =\n  seed=1\n"
                                               "  seed=2\nselect = mu-s=0.1|0.2\nexclude = mu-r=1\n[tools]\n"
                                               "blade = B\n[slurm]\noptions = --x\n")))
        alphabet = b"[]=:|,;# \n\t.-_/\\\xc3\xa9\x80\x00\xfftool01"
        rng = random.Random(11)
        path = os.path.join(self.dir, "mutated.ini")
        for _ in range(2000):
            data = bytearray(rng.choice(seeds).encode())
            for _ in range(rng.randint(1, 6)):
                at, op = rng.randrange(len(data) + 1), rng.randrange(4)
                if op == 0:
                    data[at:at] = bytes(rng.choice(alphabet) for _ in range(rng.randint(1, 4)))
                elif op == 1:
                    del data[at:at + rng.randint(1, 30)]
                elif op == 2:
                    del data[at:]
                elif data:
                    data[rng.randrange(len(data))] = rng.randrange(256)
            with open(path, "wb") as f:
                f.write(data)
            try:
                study_file.load(path, rng.choice([[], ["a=1"], ["=x"]]), rng.choice([[], ["mu-s=0.1"], ["x"]]))
            except study_file.StudyError:
                pass
            except Exception as e:
                self.fail(f"{type(e).__name__}: {e} for the study file {bytes(data)!r}")

    def test_a_malformed_case_table_gets_a_message(self):
        for name, text in (("list.json", "[1, 2]"), ("keys.json", '{"out": "/x", "cases": [{"name": 1}]}'),
                           ("binary.json", "\x00\x01")):
            path = self.write(name, text)
            result = study(["--run-case", "0", "--cases", path])
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertIn(f"{name} is not a case table written by Study", result.stderr)
            os.makedirs(os.path.join(self.dir, name + ".d"))
            shutil.copy(path, os.path.join(self.dir, name + ".d", "study.json"))
            result = study(["collect", "--out", os.path.join(self.dir, name + ".d")])
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertNotIn("Traceback", result.stderr)


def process_state(pid):
    """The state letter of /proc/PID/stat (R, S, Z, ...), None once the process is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return None


def processes_naming(path):
    """The live processes (not zombies) with an argument that contains path (workers and drivers)."""
    pids = []
    for pid, argv in command_lines():
        if int(pid) != os.getpid() and any(path.encode() in a for a in argv) and process_state(pid) not in (None, "Z"):
            pids.append(int(pid))
    return pids


class KilledStudy(Folder):
    def test_a_child_whose_parent_died_before_it_set_pdeathsig_ends_at_once(self):
        import case_runner
        flag = os.path.join(self.dir, "ran")
        code = subprocess.run([sys.executable, "-c", f"open({flag!r}, 'w')"],
                              preexec_fn=case_runner.die_with(os.getpid() + 1000000)).returncode  # not our pid
        self.assertEqual(code, 137)
        self.assertFalse(os.path.exists(flag), "the child must not run when its parent is already gone")
        self.assertEqual(subprocess.run([sys.executable, "-c", f"open({flag!r}, 'w')"],
                                        preexec_fn=case_runner.die_with(os.getpid())).returncode, 0)
        self.assertTrue(os.path.exists(flag))

    def test_workers_and_drivers_die_with_a_study_killed_by_sigkill(self):
        out = os.path.join(self.dir, "out")
        path = self.fake_study("mu-s = 0.1, 0.2", fixed="steps = 400\nstep-seconds = 0.05\n")  # 20 s a case
        first = subprocess.Popen(STUDY + [path, "--out", out, "--jobs", "2"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL, env=dict(os.environ, DPM_BUILD_DIR=BUILD))
        try:
            drivers = [wait_for_driver(os.path.join(out, "cases", name)) for name in ("mu-s0.1", "mu-s0.2")]
            time.sleep(0.5)
            workers = [pid for pid in processes_naming(out) if pid not in drivers and pid != first.pid]
            self.assertEqual(len(workers), 2, f"two workers besides the drivers {drivers}: {workers}")
            first.kill()
            first.wait()
            end = time.monotonic() + 5.0
            while time.monotonic() < end and processes_naming(out):
                time.sleep(0.05)
            left = processes_naming(out)
            self.assertEqual(left, [], f"still running 5 s after the Study was killed (workers {workers}, "
                                       f"drivers {drivers})")
        finally:
            first.kill()
            for pid in processes_naming(out):  # only the processes of this study (their arguments name out)
                os.kill(pid, signal.SIGKILL)
        # the rerun takes the lock at once and resumes both cases from their restart files (the fake
        # driver, like the real ones, refuses a folder with an earlier run unless --restart)
        again = study([path, "--out", out, "--jobs", "2"], env={"FAKE_STEP_SECONDS": "0.001"}, timeout=60)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertEqual([r["status"] for r in self.read_csv(out)], ["finished", "finished"])
        for name in ("mu-s0.1", "mu-s0.2"):
            record = load_json(os.path.join(out, "cases", name, "case.json"))
            self.assertEqual([a["resumed"] for a in record["attempts"]], [False, True], name)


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


if __name__ == "__main__":
    unittest.main(verbosity=2)
