#!/usr/bin/python3
"""Tests of `Study calibrate` (Study/calibrate.py, Study/root_bracket.py): the root finder on known
functions; the loop recovering a value used to make its target (ParticleWallImpact, deterministic,
and the fake driver with seeded noise); a target out of reach; resuming (after --max-iterations and
after the Study was stopped mid-evaluation) without rerunning a finished case; bad input.
usage: study_calibrate_tests.py SOURCE_DIR BUILD_DIR [unittest arguments, e.g. a class name]"""
import json
import math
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
import root_bracket  # noqa: E402

CALIBRATE = [sys.executable, os.path.join(SOURCE, "Study", "study.py"), "calibrate"]
FAKE = os.path.join(SOURCE, "Tests", "study_fake_driver.py")
IMPACT = os.path.join(BUILD, "Drivers", "SelfTests", "ParticleWallImpact")
QUICK_FAKE = ["--set", "steps=1", "--set", "step-seconds=0.01"]


def calibrate(args, env=None, **kw):
    return subprocess.run(CALIBRATE + args, capture_output=True, text=True,
                          env=dict(os.environ, DPM_BUILD_DIR=BUILD, **(env or {})), **kw)


def load_json(path):
    with open(path) as f:
        return json.load(f)


def driver_runs(log):
    """The fake driver's logged argument lists of real runs (not --help or --check)."""
    if not os.path.exists(log):
        return []
    with open(log) as f:
        calls = [json.loads(line) for line in f]
    return [c for c in calls if "--help" not in c and "--check" not in c]


class Folder(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="calibrate-test-")
        self.out = os.path.join(self.dir, "cal")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def result(self):
        return load_json(os.path.join(self.out, "calibration.json"))


class RootFinder(unittest.TestCase):
    """root_bracket.search on functions with a known root (no driver)."""

    @staticmethod
    def evaluator(f, calls):
        def evaluate(xs):
            calls.append(list(xs))
            return [root_bracket.Point(x, f(x), 0.0) for x in xs]
        return evaluate

    def test_illinois_and_bisection_find_the_root_of_a_cubic(self):
        def f(x):
            return x ** 3 - 0.2  # root 0.5848...
        root = 0.2 ** (1 / 3)
        counts = {}
        for method in ("illinois", "bisection"):
            calls = []
            out = root_bracket.search(0.0, 2.0, self.evaluator(f, calls), 1e-9, 1e-12, 100, method)
            self.assertEqual(out.status, root_bracket.CONVERGED)
            self.assertLess(abs(out.best.x - root), 1e-8)
            self.assertEqual(calls[0], [0.0, 2.0])  # both ends in one batch
            for (a, b), (c, d) in zip(out.brackets, out.brackets[1:]):  # nested brackets
                self.assertTrue(a.x <= c.x < d.x <= b.x)
            counts[method] = len(calls)
        self.assertLess(counts["illinois"], counts["bisection"])  # superlinear against 1 bit a step
        self.assertLess(counts["illinois"], 15)

    def test_same_sign_at_both_ends_is_unreachable(self):
        out = root_bracket.search(0.0, 1.0, self.evaluator(lambda x: x + 1.0, []), 0.01, 1e-6, 20)
        self.assertEqual(out.status, root_bracket.UNREACHABLE)
        self.assertEqual(len(out.points), 2)

    def test_stops_at_the_resolution_and_at_max_iterations(self):
        def step(x):
            return -1.0 if x < 0.3 else 1.0  # a jump: never within the tolerance
        out = root_bracket.search(0.0, 1.0, self.evaluator(step, []), 0.1, 1e-3, 100)
        self.assertEqual(out.status, root_bracket.RESOLUTION)
        self.assertTrue(out.lower.x < 0.3 <= out.upper.x and out.upper.x - out.lower.x <= 1e-3)
        self.assertEqual(out.uncertainty(0.1)[0], out.upper.x - out.lower.x)  # no noise: the bracket
        out = root_bracket.search(0.0, 1.0, self.evaluator(step, []), 0.1, 1e-3, 3)
        self.assertEqual((out.status, len(out.points)), (root_bracket.MAX_ITERATIONS, 5))

    def test_uncertainty_of_a_linear_function(self):
        # f = 2 (x - 0.3) with a standard error 0.01 at every point: seeds part 0.01 / 2
        def evaluate(xs):
            return [root_bracket.Point(x, 2.0 * (x - 0.3), 0.01) for x in xs]
        out = root_bracket.search(0.0, 1.0, evaluate, 0.001, 1e-9, 50)
        self.assertEqual(out.status, root_bracket.CONVERGED)
        self.assertAlmostEqual(out.slope(), 2.0)
        total, seeds, stop = out.uncertainty(0.001)
        self.assertAlmostEqual(seeds, 0.005)
        self.assertLessEqual(stop, 0.001 / 2.0)
        self.assertAlmostEqual(total, math.hypot(seeds, stop))


class Recovers(Folder):
    """(a) A value used to produce the target is found again, within the stated uncertainty."""

    def test_particle_wall_impact_friction_from_its_rebound_angle(self):
        known = "0.0637"  # an oblique impact (30 deg) in gross sliding: the rebound angle falls with mu_s
        subprocess.run([IMPACT, "--out", os.path.join(self.dir, "known"), "--quiet", "--angle", "30",
                        "--mu-s", known], check=True)
        target = load_json(os.path.join(self.dir, "known", "summary.json"))["rebound_angle_deg"]
        r = calibrate(["--driver", "ParticleWallImpact", "--vary", "mu-s", "--range", "0.02:0.15",
                       "--target", f"rebound_angle_deg={target!r}", "--tolerance", "0.01", "--seeds", "2",
                       "--set", "angle=30", "--jobs", "2", "--out", self.out])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        record = self.result()
        result = record["result"]
        self.assertEqual(result["status"], "converged")
        found, u = result["value"], result["uncertainty"]
        print(f"\n  ParticleWallImpact: mu-s = {found} +- {u:.3g} (known {known}), "
              f"{result['evaluations']} evaluations", file=sys.stderr)
        self.assertLessEqual(abs(found - float(known)), u)
        self.assertLess(u, 0.002)  # and the uncertainty is a useful one
        self.assertGreater(u, 0.0)
        for row in record["evaluations"]:  # a deterministic driver: both seeds give the same result
            self.assertEqual(row["std"], 0.0)
            self.assertEqual(len(row["seed_results"]), 2)
        cases = sorted(os.listdir(os.path.join(self.out, "cases")))
        self.assertEqual(len(cases), 2 * len(record["evaluations"]))
        args = load_json(os.path.join(self.out, "cases", cases[0], "case.json"))["args"]
        self.assertIn("--seed", args)
        self.assertIn("mu-s", r.stdout)

    def test_noisy_fake_driver(self):
        # mass_fraction = 0.6 / (2.2 + 4 mu_s) + noise (std 0.004): the target 0.25 is at mu_s = 0.3
        r = calibrate(["--driver", FAKE, "--vary", "mu-s", "--range", "0.05:0.8", "--target", "mass_fraction=0.25",
                       "--tolerance", "0.003", "--seeds", "4", "--set", "noise=0.004", "--jobs", "2",
                       "--out", self.out] + QUICK_FAKE)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        record = self.result()
        result = record["result"]
        print(f"\n  fake driver with noise: mu-s = {result['value']} +- {result['uncertainty']:.3g} (known 0.3; "
              f"seeds part {result['uncertainty_seeds']:.3g}), {result['evaluations']} evaluations", file=sys.stderr)
        self.assertGreater(result["uncertainty_seeds"], 0.0)
        self.assertTrue(all(row["std"] > 0 for row in record["evaluations"]))
        self.assertLessEqual(abs(result["value"] - 0.3), 3 * result["uncertainty"])
        self.assertLess(result["uncertainty"], 0.05)
        row = record["evaluations"][-1]
        mean = sum(row["seed_results"]) / 4
        self.assertAlmostEqual(row["mean"], mean)
        self.assertAlmostEqual(row["std"], math.sqrt(sum((v - mean) ** 2 for v in row["seed_results"]) / 3))


class Unreachable(Folder):
    """(b) A target the range cannot reach stops after both ends, with a message and exit code 3."""

    def test_rebound_angle_in_the_sticking_regime(self):
        # from mu_s about 0.2 on the sphere sticks: the rebound angle is 21.68 deg at both ends
        r = calibrate(["--driver", "ParticleWallImpact", "--vary", "mu-s", "--range", "0.25:0.6", "--target",
                       "rebound_angle_deg=25", "--tolerance", "0.1", "--set", "angle=30", "--out", self.out])
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertIn("outside what the range reaches", r.stderr)
        self.assertIn("both below it", r.stderr)
        self.assertIn("mu-s = 0.25", r.stderr)
        self.assertIn("mu-s = 0.6", r.stderr)
        record = self.result()
        self.assertEqual(record["result"]["status"], "unreachable")
        self.assertEqual([row["value"] for row in record["evaluations"]], [0.25, 0.6])
        self.assertEqual(len(os.listdir(os.path.join(self.out, "cases"))), 2)

    def test_fake_driver_above_the_range(self):
        r = calibrate(["--driver", FAKE, "--vary", "mu-s", "--range", "0.1:0.5", "--target", "mass_fraction=0.9",
                       "--tolerance", "0.01", "--seeds", "2", "--jobs", "2", "--out", self.out] + QUICK_FAKE)
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertIn("both below it", r.stderr)
        self.assertEqual(len(os.listdir(os.path.join(self.out, "cases"))), 4)


class Resume(Folder):
    """(c) A rerun goes on where the last one stopped; no finished case runs twice."""

    ARGS = ["--driver", FAKE, "--vary", "mu-s", "--range", "0.05:0.8", "--target", "mass_fraction=0.25",
            "--tolerance", "0.001", "--seeds", "2", "--set", "noise=0.0005", "--jobs", "2"]

    def test_after_max_iterations(self):
        log = os.path.join(self.dir, "fake.log")
        env = {"FAKE_LOG": log}
        args = self.ARGS + ["--out", self.out] + QUICK_FAKE
        first = calibrate(args + ["--max-iterations", "2"], env)
        self.assertEqual(first.returncode, 4, first.stdout + first.stderr)
        self.assertIn("rerun with a larger --max-iterations", first.stdout)
        before = self.result()["evaluations"]
        self.assertEqual(len(before), 4)
        runs_first = driver_runs(log)
        self.assertEqual(len(runs_first), 1 + 4 * 2)  # the probe of the target key, then 4 values x 2 seeds
        stamps = {c: os.path.getmtime(os.path.join(self.out, "cases", c, "summary.json"))
                  for c in os.listdir(os.path.join(self.out, "cases"))}

        second = calibrate(args, env)
        self.assertEqual(second.returncode, 0, second.stdout + second.stderr)
        after = self.result()["evaluations"]
        self.assertGreater(len(after), 4)
        self.assertEqual(after[:4], before)  # the same history, then on
        runs_second = driver_runs(log)[len(runs_first):]
        self.assertEqual(len(runs_second), 2 * (len(after) - 4))  # only the new values ran (no probe)
        outs = [run[run.index("--out") + 1] for run in driver_runs(log)[1:]]
        self.assertEqual(len(outs), len(set(outs)))  # no case folder ran twice
        for case, stamp in stamps.items():
            self.assertEqual(os.path.getmtime(os.path.join(self.out, "cases", case, "summary.json")), stamp)
            self.assertEqual(len(load_json(os.path.join(self.out, "cases", case, "case.json"))["attempts"]), 1)

        found = self.result()["result"]
        third = calibrate(args, env)  # all done: nothing runs, the same result
        self.assertEqual(third.returncode, 0)
        self.assertIn("0 case(s) run now", third.stdout)
        self.assertEqual(len(driver_runs(log)), len(runs_first) + len(runs_second))
        again = self.result()["result"]
        self.assertEqual({k: v for k, v in again.items() if k != "cases_run_now"},
                         {k: v for k, v in found.items() if k != "cases_run_now"})

    def test_after_the_study_is_stopped_mid_evaluation(self):
        log = os.path.join(self.dir, "fake.log")
        env = dict(os.environ, DPM_BUILD_DIR=BUILD, FAKE_LOG=log)
        args = self.ARGS + ["--out", self.out, "--set", "steps=4", "--set", "step-seconds=0.25"]
        study = subprocess.Popen(CALIBRATE + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        history = os.path.join(self.out, "calibration.json")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:  # the two ends are done and the first inner value runs
            record = load_json(history) if os.path.exists(history) else {"evaluations": []}
            if len(record["evaluations"]) >= 2 and len(os.listdir(os.path.join(self.out, "cases"))) > 4:
                break
            time.sleep(0.1)
        time.sleep(0.3)
        study.send_signal(signal.SIGTERM)
        stdout, stderr = study.communicate(timeout=60)
        self.assertEqual(study.returncode, 130, stdout + stderr)
        self.assertIn("rerun the same command", stderr)
        finished = [c for c in os.listdir(os.path.join(self.out, "cases"))
                    if os.path.exists(os.path.join(self.out, "cases", c, "summary.json"))]
        self.assertGreaterEqual(len(finished), 4)
        runs_before = len(driver_runs(log))
        again = calibrate(args, {"FAKE_LOG": log, "FAKE_STEP_SECONDS": "0.01"})
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        for case in finished:
            attempts = load_json(os.path.join(self.out, "cases", case, "case.json"))["attempts"]
            self.assertEqual(len(attempts), 1, case)
        outs = [run[run.index("--out") + 1] for run in driver_runs(log)[runs_before:]]
        self.assertFalse(set(outs) & {os.path.join(self.out, "cases", c) for c in finished})


    def test_other_fixed_options_are_refused_unless_replace(self):
        args = self.ARGS + ["--out", self.out, "--max-iterations", "1"] + QUICK_FAKE
        self.assertEqual(calibrate(args).returncode, 4)
        other = calibrate(args + ["--set", "mu-r=0.2"])
        self.assertEqual(other.returncode, 2, other.stdout + other.stderr)
        self.assertIn("other fixed", other.stderr)
        replaced = calibrate(args + ["--set", "mu-r=0.2", "--replace"])
        self.assertEqual(replaced.returncode, 4, replaced.stdout + replaced.stderr)
        for row in self.result()["evaluations"]:
            case = load_json(os.path.join(self.out, "cases", row["cases"][0], "summary.json"))
            self.assertEqual(case["parameters"]["mu-r"], 0.2)


class BadInput(Folder):
    """(d) Bad input: exit code 2, a message naming the option, nothing written, no driver run."""

    def expect_refused(self, args, *words, driver=None):
        log = os.path.join(self.dir, "fake.log")
        base = {"--driver": driver or FAKE, "--vary": "mu-s", "--range": "0.1:0.5", "--target": "mass_fraction=0.25",
                "--tolerance": "0.01", "--seeds": "2", "--out": self.out}
        given = dict(zip(args[::2], args[1::2]))
        line = [f"{k}={v}" for k, v in dict(base, **given).items() if v is not None]  # --range=-1:0.5
        r = calibrate(line + (QUICK_FAKE if driver is None else []), {"FAKE_LOG": log})
        self.assertEqual(r.returncode, 2, f"{args}: {r.stdout + r.stderr}")
        for word in words:
            self.assertIn(word, r.stderr, args)
        self.assertNotIn("Traceback", r.stderr)
        self.assertFalse(os.path.exists(self.out), f"{args}: the folder was made")
        self.assertEqual([run for run in driver_runs(log) if self.out in " ".join(run)], [], args)

    def test_refusals(self):
        self.expect_refused(["--driver", "NoSuchDriver"], "option --driver", "NoSuchDriver")
        self.expect_refused(["--range", "0.5:0.1"], "option --range", "below")
        self.expect_refused(["--range", "0.2:0.2"], "option --range")
        self.expect_refused(["--range", "0.1"], "option --range", "LO:HI")
        self.expect_refused(["--range", "a:1"], "option --range", "not a number")
        self.expect_refused(["--range", "-1:0.5"], "option --range", "refuses mu-s = -1")  # the driver's --check
        self.expect_refused(["--target", "no_such_key=1"], "option --target", "no_such_key")
        self.expect_refused(["--target", "mass_fractoin=1"], "option --target", "did you mean mass_fraction")
        self.expect_refused(["--target", "mass_fraction"], "option --target", "KEY=VALUE")
        self.expect_refused(["--target", "mass_fraction=nan"], "option --target", "finite")
        self.expect_refused(["--target", None], "--target", "required")
        self.expect_refused(["--tolerance", "0"], "option --tolerance", "tolerance > 0")
        self.expect_refused(["--tolerance", "-1"], "option --tolerance")
        self.expect_refused(["--tolerance", "x"], "--tolerance")
        self.expect_refused(["--seeds", "0"], "option --seeds", "seeds >= 1")
        self.expect_refused(["--vary", "mu-q"], "option --vary", "mu-q")
        self.expect_refused(["--vary", "quiet"], "option --vary")
        self.expect_refused(["--vary", "force"], "option --vary", "switch")
        self.expect_refused(["--set", "seed=3"], "option --set", "seed")
        self.expect_refused(["--set", "mu-q=3"], "option --set", "mu-q")
        self.expect_refused(["--jobs", "0"], "option --jobs")
        self.expect_refused(["--resolution", "0"], "option --resolution")

    def test_a_target_missing_from_a_real_drivers_summary(self):
        self.expect_refused(["--vary", "mu-s", "--range", "0.02:0.15", "--target", "rebound_angel_deg=30",
                             "--set", "angle=30"], "option --target", "did you mean rebound_angle_deg",
                            driver="ParticleWallImpact")


if __name__ == "__main__":
    unittest.main(verbosity=2)
