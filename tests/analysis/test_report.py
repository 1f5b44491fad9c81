"""End-to-end: the CLI on fixture stores writes every expected figure and table."""

import glob
import os
import re
import shutil
import sqlite3
import tempfile
import unittest

import pandas as pd

import support
import fixture_store

def _axis(stem, telemetry=True):
    """The figures of one numeric axis and facet: main measures, milestones, telemetry."""
    return [stem, stem + "_milestones"] + ([stem + "_telemetry1"] if telemetry else [])


DISTRIBUTIONS = ("clustered", "powerlaw", "random")
FIGURES = {
    "exp1": [f"exp1_boxplot_distribution-{d}" for d in DISTRIBUTIONS]
    + [f for d in DISTRIBUTIONS for f in _axis(f"axis_count_distribution-{d}")]
    + ["axis_distribution_boxplot", "timeseries_collected"],
    "exp2": [f"exp2_milestones_distribution-{d}" for d in DISTRIBUTIONS]
    + ["axis_distribution_boxplot", "timeseries_collected"],
    "exp3": ["exp3_scaling_all", "exp3_boxplot_all", "exp3_slopes_all", "timeseries_collected"]
    + _axis("axis_size_m_all"),
    "variants": ["exp2_milestones_all", "axis_algorithms_boxplot", "timeseries_collected"],
    "single": [f"exp2_milestones_distribution-{d}" for d in ("clustered", "random")]
    + ["axis_distribution_boxplot", "timeseries_collected"],
    "robots": ["exp2_milestones_robots-4", "exp2_milestones_robots-8",
               "exp2_milestones_robots-16", "exp2_milestones_robots-32",
               "timeseries_collected"] + _axis("axis_robots_all", telemetry=False),
}
COMMON_TABLES = ["summary", "sweep_metadata", "timeseries_collected"]
TABLES = {"exp1": ["comparisons", "paper_claims", "axis_count", "axis_distribution",
                   "axis_distribution_tests"],
          "exp2": ["comparisons", "exp2_intervals", "exp2_table2", "exp2_milestone_tests",
                   "paper_claims", "axis_distribution", "axis_distribution_tests"],
          "exp3": ["comparisons", "exp3_slopes", "paper_claims", "axis_size_m"],
          "variants": ["comparisons", "exp2_intervals", "exp2_table2", "exp2_milestone_tests",
                       "paper_claims", "axis_algorithms", "axis_algorithms_tests"],
          "single": ["exp2_intervals", "axis_distribution", "axis_distribution_tests"],
          "robots": ["comparisons", "exp2_intervals", "exp2_milestone_tests", "axis_robots"]}
PAPER_SWEEPS = ("exp1", "exp2", "exp3", "variants")
VERDICTS = {"yes", "partly", "no", "not checked"}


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
    pdfs = {os.path.basename(p)[:-4] for p in glob.glob(os.path.join(out_dir, "*.pdf"))}
    case.assertEqual(pngs, svgs)
    case.assertEqual(pngs, pdfs)
    case.assertEqual({f"{p}.pdf" for p in pngs}, {x for x in links if x.endswith(".pdf")})
    case.assertEqual({f"{p}.png" for p in pngs}, {x for x in links if x.endswith(".png")})
    csvs = {os.path.basename(p) for p in glob.glob(os.path.join(out_dir, "*.csv"))}
    case.assertEqual(csvs, {x for x in links if x.endswith(".csv")})
    with open(os.path.join(out_dir, "report.html"), encoding="utf-8") as handle:
        page = handle.read()
    case.assertEqual(page.count("src='data:image/png;base64,"), len(pngs))
    case.assertNotRegex(page, r"(src|href)=['\"](?!data:|#)")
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


    def test_robots_sweep_draws_completion_against_robots_with_bands(self):
        out = self._report("robots")
        table = pd.read_csv(os.path.join(out, "axis_robots.csv"))
        completion = table[table["measure"] == "completion_s"]
        self.assertEqual(sorted(set(completion["swarm.robots"])), [4, 8, 16, 32])
        self.assertEqual(sorted(set(completion["algorithm"])), ["arpc", "cpfa"])
        self.assertEqual(len(completion), 8)
        self.assertTrue((completion["n"] == 5).all())
        self.assertTrue((completion["mean_ci_low"] < completion["mean"]).all())
        self.assertTrue((completion["mean"] < completion["mean_ci_high"]).all())
        # more robots, faster: the synthetic model scales pickups with 16 / robots
        cpfa = completion[completion["algorithm"] == "cpfa"].sort_values("swarm.robots")
        self.assertTrue((cpfa["mean"].diff().dropna() < 0).all())
        with open(os.path.join(out, "axis_robots_all.svg"), encoding="utf-8") as handle:
            svg = handle.read()
        # one 95 % band per algorithm and panel (completion, time to 100 %), text kept as text
        self.assertGreaterEqual(len(re.findall(r'id="PolyCollection_\d+"', svg)), 4)
        for text in ("Number of robots", "CPFA", "ARPC", "Completion time"):
            self.assertRegex(svg, f"<text[^>]*>{text}")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as handle:
            markdown = handle.read()
        self.assertIn("## Number of robots: every measure", markdown)
        self.assertIn("against number of robots", markdown)

    def test_paper_sweeps_get_the_claims_table_first(self):
        for sweep in FIGURES:
            with self.subTest(sweep=sweep):
                out = self._report(sweep)
                path = os.path.join(out, "paper_claims.csv")
                self.assertEqual(os.path.exists(path), sweep in PAPER_SWEEPS)
                if sweep not in PAPER_SWEEPS:
                    continue
                claims = pd.read_csv(path, keep_default_na=False)
                self.assertTrue(set(claims["verdict"]) <= VERDICTS, set(claims["verdict"]))
                self.assertTrue((claims["paper"] != "").all())
                with open(os.path.join(out, "report.html"), encoding="utf-8") as handle:
                    page = handle.read()
                # results first: the claims, then the figures, the metadata last
                headings = re.findall(r"<h2 id='[^']*'>([^<]*)</h2>", page)
                self.assertEqual(headings[0], "The paper&#x27;s claims, checked")
                self.assertEqual(headings[-1], "Sweep metadata")
                self.assertLess(page.index("<table class='claims'>"), page.index("<figure>"))
                self.assertLess(page.rindex("<figure>"), page.index(">Sweep metadata</h2>"))

    def test_fewer_replicates_than_the_paper_is_said_at_the_top(self):
        with open(os.path.join(self._report("exp2"), "report.md"), encoding="utf-8") as handle:
            lines = handle.read().splitlines()
        self.assertTrue(lines[2].startswith("> **Fewer than 50 replicates.**"), lines[:4])
        self.assertIn("exp2: 8", lines[2])

    def test_exp2_milestone_stars_and_exp3_paper_slopes(self):
        tests = pd.read_csv(os.path.join(self._report("exp2"), "exp2_milestone_tests.csv"))
        self.assertEqual(len(tests), 3 * 10 * 3)  # distributions x milestones x pairs
        self.assertTrue(set(tests["stars"]) <= {"***", "**", "*", "-"})
        slopes = pd.read_csv(os.path.join(self._report("exp3"), "exp3_slopes.csv"))
        paper = dict(zip(slopes["algorithm"], slopes["paper_slope_per_2m_step_s"]))
        self.assertEqual((paper["arpc"], paper["gpfa"]), (404.0, 519.0))
        with open(os.path.join(self._report("exp3"), "exp3_slopes_all.svg"),
                  encoding="utf-8") as handle:
            self.assertRegex(handle.read(), "<text[^>]*>paper")

    def _styled_report(self, name, text):
        """(style file, output folder, result) of an exp3 report with a style file of `text`."""
        style, out = os.path.join(self.tmp, f"{name}.mplstyle"), os.path.join(self.tmp, name)
        with open(style, "w", encoding="utf-8") as handle:
            handle.write(text)
        return style, out, support.run_cli("report", self.store, "--out", out, "--sweep", "exp3",
                                           "--style", style)

    def test_a_style_file_applies_and_a_bad_one_writes_nothing(self):
        _, out, result = self._styled_report("serif", "font.family: serif\naxes.labelsize: 11\n")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "exp3_scaling_all.svg"), encoding="utf-8") as handle:
            svg = handle.read()
        self.assertTrue("DejaVu Serif" in svg and "font: 11px" in svg)
        bad, out, result = self._styled_report("bad", "font.sise: 14\n")
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(bad, result.stderr)
        self.assertIn("font.sise", result.stderr)
        self.assertFalse(os.path.exists(out))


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
