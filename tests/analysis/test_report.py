"""End-to-end: the CLI on fixture stores writes every expected figure and table."""

import glob
import os
import re
import shutil
import sqlite3
import tempfile
import unittest

import support
import fixture_store

FIGURES = {
    "exp1": [f"exp1_boxplot_distribution-{d}" for d in ("clustered", "powerlaw", "random")],
    "exp2": [f"exp2_milestones_distribution-{d}" for d in ("clustered", "powerlaw", "random")],
    "exp3": ["exp3_scaling_all", "exp3_boxplot_all"],
    "variants": ["exp2_milestones_all"],
    "single": [f"exp2_milestones_distribution-{d}" for d in ("clustered", "random")],
}
COMMON_TABLES = ["summary", "sweep_metadata"]
TABLES = {"exp1": ["comparisons"], "exp2": ["comparisons", "exp2_intervals", "exp2_table2"],
          "exp3": ["comparisons", "exp3_slopes"],
          "variants": ["comparisons", "exp2_intervals", "exp2_table2"],
          "single": ["exp2_intervals"]}


def assert_report_complete(case, out_dir):
    """report.md/.html exist; every file report.md links exists; every figure has PNG + SVG;
    the HTML embeds every figure and links nothing outside itself."""
    with open(os.path.join(out_dir, "report.md"), encoding="utf-8") as handle:
        markdown = handle.read()
    links = set(re.findall(r"\]\(([^)]+)\)", markdown))
    for link in links:
        case.assertTrue(os.path.isfile(os.path.join(out_dir, link)), link)
    pngs = {os.path.basename(p)[:-4] for p in glob.glob(os.path.join(out_dir, "*.png"))}
    svgs = {os.path.basename(p)[:-4] for p in glob.glob(os.path.join(out_dir, "*.svg"))}
    case.assertEqual(pngs, svgs)
    case.assertEqual({f"{p}.png" for p in pngs}, {x for x in links if x.endswith(".png")})
    csvs = {os.path.basename(p) for p in glob.glob(os.path.join(out_dir, "*.csv"))}
    case.assertEqual(csvs, {x for x in links if x.endswith(".csv")})
    with open(os.path.join(out_dir, "report.html"), encoding="utf-8") as handle:
        page = handle.read()
    case.assertEqual(page.count("src='data:image/png;base64,"), len(pngs))
    case.assertNotRegex(page, r"(src|href)=['\"](?!data:)")
    return pngs, csvs


class FixtureReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="sf_analysis_")
        cls.store = fixture_store.build_fixture_store(os.path.join(cls.tmp, "fixture.sqlite"))
        cls.results = {}
        for sweep in FIGURES:  # one report per sweep, shared by the tests
            out = os.path.join(cls.tmp, "out_" + sweep)
            cls.results[sweep] = (out, support.run_cli("report", cls.store, "--out", out,
                                                       "--sweep", sweep))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def _report(self, sweep):
        out, result = self.results[sweep]
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")
        return out

    def test_every_sweep_style_writes_its_figures_and_tables(self):
        for sweep, figures in FIGURES.items():
            with self.subTest(sweep=sweep):
                pngs, csvs = assert_report_complete(self, self._report(sweep))
                self.assertEqual(pngs, set(figures))
                self.assertEqual(csvs, {t + ".csv" for t in COMMON_TABLES + TABLES[sweep]})

    def test_report_says_what_is_missing(self):
        with open(os.path.join(self._report("single"), "report.md"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("Table 2 compares GPFA with ARPC", text)
        self.assertIn("no pairwise tests", text)
        with open(os.path.join(self._report("variants"), "report.md"), encoding="utf-8") as f:
            self.assertIn("arpc (paper)", f.read())

    def test_censored_runs_are_counted_and_explained(self):
        out = self._report("exp1")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as handle:
            text = handle.read()
        db = sqlite3.connect(self.store)
        expected = db.execute(
            "SELECT COUNT(*) FROM runs r JOIN sweeps s USING (sweep_id) LEFT JOIN milestones m "
            "ON m.run_id = r.run_id AND m.kind = 'pickup' AND m.fraction = 1.0 "
            "WHERE s.name = 'exp1' AND m.time_s IS NULL").fetchone()[0]
        db.close()
        self.assertGreater(expected, 0)  # the fixture must contain censored runs
        self.assertIn(f"{expected} of 162 finished run(s) did not reach 100 %", text)

    def test_student_option_changes_the_caption(self):
        out = os.path.join(self.tmp, "out_student")
        result = support.run_cli("report", self.store, "--out", out, "--sweep", "exp1",
                                 "--t-test", "student")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as handle:
            self.assertIn("Student's t-test", handle.read())


class RealStoreTest(unittest.TestCase):
    """SF_FIXTURE_STORE=/path/store.sqlite: a report per sweep of a real store."""

    @unittest.skipUnless(os.environ.get("SF_FIXTURE_STORE"), "SF_FIXTURE_STORE not set")
    def test_every_sweep_of_the_real_store(self):
        store = os.environ["SF_FIXTURE_STORE"]
        db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
        sweep_ids = [row[0] for row in db.execute("SELECT sweep_id FROM sweeps")]
        db.close()
        with tempfile.TemporaryDirectory() as tmp:
            for sweep_id in sweep_ids:
                out = os.path.join(tmp, str(sweep_id))
                result = support.run_cli("report", store, "--out", out, "--sweep", str(sweep_id))
                self.assertEqual(result.returncode, 0, result.stderr)
                pngs, _ = assert_report_complete(self, out)
                self.assertTrue(pngs, f"sweep {sweep_id}: no figure")


if __name__ == "__main__":
    unittest.main()
