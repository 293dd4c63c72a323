#!/usr/bin/python3
"""Tests of Study archive and --from-archive with the fake driver: finished cases carried to a fresh
folder and skipped there, archives merged, collect from an archive, a case archived with other
options rerun, bad archives refused, and a stopped case resumed from its archived restart file.
usage: study_archive_tests.py SOURCE_DIR BUILD_DIR"""
import json
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_test_support import Folder, load_json, read_calls, read_text, study  # noqa: E402


class Archives(Folder):
    """Study archive and --from-archive: finished cases carried to a fresh folder, merged, refused."""

    def test_archived_cases_are_skipped_in_a_fresh_folder_and_collected_the_same(self):
        out, log = os.path.join(self.dir, "out"), os.path.join(self.dir, "argv.log")
        path = self.fake_study("mu-s = 0.1, 0.2, 0.4")
        first = study([path, "--out", out, "--select", "mu-s=0.1|0.2"])
        self.assertEqual(first.returncode, 0, first.stderr)
        kept = os.path.join(self.dir, "kept", "cases.json")
        saved = study(["archive", path, "--out", out, "--to", kept])
        self.assertEqual(saved.returncode, 0, saved.stderr)
        self.assertIn("2 finished case(s)", saved.stdout)
        record = load_json(kept)
        self.assertEqual(sorted(record["cases"]), ["mu-s0.1", "mu-s0.2"])
        self.assertNotIn(self.dir, read_text(kept), "an archive names no folder of this machine")
        fresh = os.path.join(self.dir, "fresh")
        again = study([path, "--out", fresh, "--from-archive", kept], env={"FAKE_LOG": log})
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("2 case(s) restored", again.stdout)
        self.assertEqual([c[c.index("--mu-s") + 1] for c in read_calls(log) if "--out" in c], ["0.4"],
                         "only the case missing from the archive runs")
        before = {r["case"]: r for r in self.read_csv(out)}
        after = {r["case"]: r for r in self.read_csv(fresh)}
        for name in ("mu-s0.1", "mu-s0.2"):
            self.assertEqual(after[name], before[name])
        restored = load_json(os.path.join(fresh, "cases", "mu-s0.1", "summary.json"))
        self.assertEqual(restored["parameters"]["out"], os.path.join(fresh, "cases", "mu-s0.1"))
        self.assertEqual(after["mu-s0.4"]["status"], "finished")
        merged = study(["archive", "--out", fresh, "--to", kept])
        self.assertEqual(merged.returncode, 0, merged.stderr)
        self.assertEqual(sorted(load_json(kept)["cases"]), ["mu-s0.1", "mu-s0.2", "mu-s0.4"])

    def test_collect_from_an_archive_alone(self):
        out = os.path.join(self.dir, "out")
        path = self.fake_study("mu-s = 0.1, 0.2")
        self.assertEqual(study([path, "--out", out]).returncode, 0)
        kept = os.path.join(self.dir, "cases.json")
        self.assertEqual(study(["archive", path, "--out", out, "--to", kept]).returncode, 0)
        other = os.path.join(self.dir, "other")
        result = study(["collect", path, "--out", other, "--from-archive", kept])
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual([r["status"] for r in self.read_csv(other)], ["finished", "finished"])
        table = load_json(os.path.join(other, "study.json"))  # the fixed options, for validation_report
        self.assertEqual((table["out"], table["fixed"]), (other, load_json(os.path.join(out, "study.json"))["fixed"]))
        self.assertEqual(study(["collect", "--out", other]).returncode, 0, "the folder is a study folder now")

    def test_a_case_archived_with_other_options_is_left_out_and_rerun(self):
        out, log = os.path.join(self.dir, "out"), os.path.join(self.dir, "argv.log")
        path = self.fake_study("mu-s = 0.1")
        self.assertEqual(study([path, "--out", out]).returncode, 0)
        kept = os.path.join(self.dir, "cases.json")
        self.assertEqual(study(["archive", path, "--out", out, "--to", kept]).returncode, 0)
        result = study([path, "--out", os.path.join(self.dir, "seed7"), "--set", "seed=7", "--from-archive", kept],
                       env={"FAKE_LOG": log})
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("1 archived with other options left out (first: mu-s0.1)", result.stdout)
        self.assertEqual(len([c for c in read_calls(log) if "--out" in c]), 1)

    def test_a_stopped_case_resumes_from_its_archived_restart_file_in_a_fresh_folder(self):
        out, log = os.path.join(self.dir, "out"), os.path.join(self.dir, "argv.log")
        path = self.fake_study("mu-s = 0.1", fixed="steps = 40\nstep-seconds = 0.05\n")
        self.kill_case_half_way(path, out)
        kept = os.path.join(self.dir, "kept", "cases.json")
        self.assertEqual(study(["archive", path, "--out", out, "--to", kept]).returncode, 0)
        self.assertEqual(load_json(kept)["cases"], {}, "without --with-restarts a stopped case is not kept")
        saved = study(["archive", path, "--out", out, "--to", kept, "--with-restarts"])
        self.assertEqual(saved.returncode, 0, saved.stderr)
        restart = os.path.join(self.dir, "kept", "cases-restarts", "mu-s0.1.restart")
        self.assertTrue(os.path.isfile(restart))
        self.assertEqual(load_json(kept)["cases"]["mu-s0.1"]["restart"], "mu-s0.1.restart")
        fresh = os.path.join(self.dir, "fresh")
        again = study([path, "--out", fresh, "--from-archive", kept], env={"FAKE_LOG": log}, timeout=60)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assert_resumed_as_if_never_stopped(os.path.join(fresh, "cases", "mu-s0.1"))
        self.assertEqual(study(["archive", path, "--out", fresh, "--to", kept, "--with-restarts"]).returncode, 0)
        self.assertIn("summary", load_json(kept)["cases"]["mu-s0.1"])
        self.assertFalse(os.path.exists(restart), "a finished case's restart file is removed from the archive")

    def test_a_file_that_is_not_an_archive_is_refused(self):
        path = self.fake_study("mu-s = 0.1")
        for name, text in (("bad.json", "{not json"), ("other.json", '{"cases": []}')):
            result = study([path, "--out", os.path.join(self.dir, "out"), "--from-archive", self.write(name, text)])
            self.assertEqual(result.returncode, 2, result.stdout)
            self.assertIn("option --from-archive", result.stderr)
            self.assertIn("Study archive", result.stderr)
        lost = self.write("lost.json", json.dumps({"format": "dpm-study-archive-1", "cases": {
            "mu-s0.1": {"args": ["--steps", "2", "--step-seconds", "0.02", "--mu-s", "0.1"], "restart": "x.restart"}}}))
        result = study([path, "--out", os.path.join(self.dir, "out"), "--from-archive", lost])
        self.assertEqual(result.returncode, 2, result.stdout)
        self.assertIn("lost-restarts/mu-s0.1.restart is missing", result.stderr)  # the name kept_file gives
        missing = study(["archive", path, "--out", os.path.join(self.dir, "none")])
        self.assertEqual(missing.returncode, 2)
        self.assertIn("--to", missing.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
