"""Bad input: one line on stderr, exit status 2, nothing written."""

import os
import shutil
import sqlite3
import tempfile
import unittest

import support
import fixture_store

HIDE_PACKAGE = """
import runpy, sys
class Hide:
    def find_spec(self, name, path=None, target=None):
        if name == {name!r} or name.startswith({name!r} + "."):
            raise ImportError("hidden by the test")
sys.meta_path.insert(0, Hide())
sys.argv = ["swarmforage_analysis"] + sys.argv[1:]
runpy.run_module("swarmforage_analysis", run_name="__main__")
"""


class CliErrorTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sf_analysis_err_")
        self.out = os.path.join(self.tmp, "out")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def assert_fails_cleanly(self, result, fragment):
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertFalse(os.path.exists(self.out))

    def test_missing_package_names_the_debian_package(self):
        for name in ("numpy", "scipy", "pandas", "matplotlib"):
            with self.subTest(package=name):
                result = support.run_cli("report", "x.sqlite", "--out", self.out,
                                         python_code=HIDE_PACKAGE.format(name=name))
                self.assertEqual(result.returncode, 2)
                self.assertEqual(result.stderr, f"swarmforage report: missing Python package "
                                 f"{name}: install Debian package python3-{name}\n")

    def test_not_sqlite(self):
        path = os.path.join(self.tmp, "notes.sqlite")
        with open(path, "w") as handle:
            handle.write("just text\n" * 20)
        before = sorted(os.listdir(self.tmp))
        self.assert_fails_cleanly(support.run_cli("report", path, "--out", self.out),
                                  "not an SQLite database")
        self.assertEqual(sorted(os.listdir(self.tmp)), before)

    def test_sqlite_without_runs(self):
        path = os.path.join(self.tmp, "other.sqlite")
        db = sqlite3.connect(path)
        db.execute("CREATE TABLE sweeps (x)")
        db.commit()
        db.close()
        self.assert_fails_cleanly(support.run_cli("report", path, "--out", self.out),
                                  "no runs table")

    def test_missing_file(self):
        self.assert_fails_cleanly(
            support.run_cli("report", os.path.join(self.tmp, "nope.sqlite"), "--out", self.out),
            "no such store file")

    def test_several_sweeps_need_a_choice_and_unknown_names_fail(self):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "f.sqlite"))
        self.assert_fails_cleanly(support.run_cli("report", store, "--out", self.out),
                                  "choose one with --sweep")
        self.assert_fails_cleanly(
            support.run_cli("report", store, "--out", self.out, "--sweep", "exp9"),
            "no sweep 'exp9'")

    def test_sweep_by_id(self):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "f.sqlite"),
                                                  fixture_store.default_specs()[:2])
        result = support.run_cli("report", store, "--out", self.out, "--sweep", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(self.out, "report.md"), encoding="utf-8") as handle:
            self.assertIn("sweep exp2 (id 2)", handle.readline())

    def test_damaged_values_name_the_table_column_and_run(self):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "f.sqlite"),
                                                  fixture_store.default_specs()[:1])
        db = sqlite3.connect(store)
        db.execute("UPDATE runs SET completion_s = 'soon' WHERE run_id = (SELECT MIN(run_id) "
                   "FROM runs)")
        db.commit()
        db.close()
        self.assert_fails_cleanly(support.run_cli("report", store, "--out", self.out),
                                  "damaged store: runs.completion_s of run")

    def test_no_finished_run_is_a_report_not_a_traceback(self):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "f.sqlite"),
                                                  fixture_store.default_specs()[:1])
        db = sqlite3.connect(store)
        db.execute("DELETE FROM milestones")
        db.execute("DELETE FROM runs")
        db.commit()
        db.close()
        result = support.run_cli("report", store, "--out", self.out)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(self.out, "report.md"), encoding="utf-8") as handle:
            self.assertIn("no finished runs", handle.read())

    def test_a_folder_with_other_files_is_refused_and_a_report_replaced_whole(self):
        store = fixture_store.build_fixture_store(os.path.join(self.tmp, "f.sqlite"),
                                                  fixture_store.default_specs()[:2])
        self.assertEqual(support.run_cli("report", store, "--out", self.out, "--sweep", "1")
                         .returncode, 0)
        first = set(os.listdir(self.out))
        self.assertEqual(support.run_cli("report", store, "--out", self.out, "--sweep", "2")
                         .returncode, 0)
        second = set(os.listdir(self.out))
        from swarmforage_analysis.output_dir import manifest_of
        self.assertEqual(manifest_of(self.out) | {".swarmforage-report"}, second)
        self.assertTrue(first - second, "the two sweeps' reports should differ in files")
        with open(os.path.join(self.out, "mine.txt"), "w") as handle:
            handle.write("notes")
        result = support.run_cli("report", store, "--out", self.out, "--sweep", "1")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("not part of a swarmforage report (e.g. mine.txt)", result.stderr)
        self.assertEqual(set(os.listdir(self.out)), second | {"mine.txt"})


if __name__ == "__main__":
    unittest.main()
