"""Experiment II style: milestone curves and the final-phase intervals (the paper's Table 2)."""

import itertools

import pandas as pd

from swarmforage_analysis import paper_values, stats
from swarmforage_analysis.document import Figure, Section, Table
from swarmforage_analysis.model import (ARENA, COUNT, DISTRIBUTION, MILESTONE_STEPS, ROBOTS,
                                        cap_facets, constant_value, facet_slug, facet_title,
                                        facets, milestone_table, title_of)
from swarmforage_analysis.plots import grouped_boxplot, new_figure
from swarmforage_analysis.render import PRINT_WIDTH_IN, save_figure

INTERVALS = (("80_90", 8, 9), ("90_100", 9, 10))  # name, from milestone k, to milestone k


def run_milestones(data, done, kind):
    """Milestone times (done.index x k = 1..10); NaN where a run did not reach a milestone."""
    table = milestone_table(data.milestones, kind)
    return table.reindex(done["run_id"]).set_axis(done.index, axis=0)


def interval_rows(done, times, design):
    """Per facet and algorithm: per-run interval durations, then mean/median/sd over runs."""
    rows = []
    for facet, group in facets(done, design.cell_columns):
        for algorithm in design.algorithms:
            runs = group[group["algorithm"] == algorithm]
            if runs.empty:
                continue
            row = dict(facet, algorithm=algorithm, n_runs=len(runs))
            for name, start, end in INTERVALS:
                duration = (times.loc[runs.index, end] - times.loc[runs.index, start]).dropna()
                row.update({f"n_{name}": len(duration), f"mean_{name}_s": duration.mean(),
                            f"median_{name}_s": duration.median(),
                            f"sd_{name}_s": duration.std(ddof=1)})
            rows.append(row)
    return pd.DataFrame(rows)


def _paper_columns(distribution):
    published = paper_values.TABLE2.get(str(distribution))
    if published is None:
        return {}
    return {"paper_gpfa_80_90_s": published["gpfa_80_90"],
            "paper_arpc_80_90_s": published["arpc_80_90"],
            "paper_gpfa_90_100_s": published["gpfa_90_100"],
            "paper_arpc_90_100_s": published["arpc_90_100"],
            "paper_endgame_improvement_pct": published["endgame_pct"]}


def table2_rows(intervals, done, design):
    """The paper's Table 2 layout: GPFA vs each ARPC label, means of per-run durations."""
    arpc_labels = [a for a in design.algorithms if a.startswith("arpc")]
    rows = []
    for facet, group in facets(intervals, design.cell_columns):
        gpfa = group[group["algorithm"] == "gpfa"]
        for label in arpc_labels:
            arpc = group[group["algorithm"] == label]
            if gpfa.empty or arpc.empty:
                continue
            g, a = gpfa.iloc[0], arpc.iloc[0]
            row = dict(facet, arpc_label=label,
                       gpfa_80_90_mean_s=g["mean_80_90_s"], arpc_80_90_mean_s=a["mean_80_90_s"],
                       gpfa_90_100_mean_s=g["mean_90_100_s"],
                       arpc_90_100_mean_s=a["mean_90_100_s"],
                       endgame_improvement_pct=stats.endgame_improvement_pct(
                           g["mean_90_100_s"], a["mean_90_100_s"]))
            # How many runs each mean is over: a run that did not reach a milestone (unfinished
            # at the time limit) has no interval and is left out.
            for prefix, source in (("gpfa", g), ("arpc", a)):
                row.update({f"{prefix}_n_runs": int(source["n_runs"]),
                            f"{prefix}_n_80_90": int(source["n_80_90"]),
                            f"{prefix}_n_90_100": int(source["n_90_100"])})
            distribution = facet.get(DISTRIBUTION, constant_value(done, DISTRIBUTION))
            row.update(_paper_columns(distribution))
            rows.append(row)
    return pd.DataFrame(rows)


def milestone_frame(group, times, design):
    """Long frame: one row per run and milestone k (time, censored at sim_time_s if the run
    did not reach it), for the box plots and tests."""
    rows = []
    for k in MILESTONE_STEPS:
        reached = times.loc[group.index, k]
        rows.append(pd.DataFrame({
            "run_id": group["run_id"].to_numpy(), "algorithm": group["algorithm"].to_numpy(),
            "replicate": group["replicate"].to_numpy(), "seed": group["seed"].to_numpy(),
            "milestone": k, "time_s": reached.fillna(group["sim_time_s"]).to_numpy(dtype=float),
            "censored": reached.isna().to_numpy()}))
    return pd.concat(rows, ignore_index=True)


def milestone_tests(long, facet, design, welch):
    """t-test (the paper's stars), Mann-Whitney per milestone and algorithm pair."""
    rows = []
    present = [a for a in design.algorithms if (long["algorithm"] == a).any()]
    for k in MILESTONE_STEPS:
        at = long[long["milestone"] == k]
        for first, second in itertools.combinations(present, 2):
            a = at.loc[at["algorithm"] == first, "time_s"]
            b = at.loc[at["algorithm"] == second, "time_s"]
            _, t_p = stats.t_test(a, b, welch=welch)
            _, u_p = stats.mann_whitney(a, b)
            rows.append(dict(facet, milestone_pct=10 * k, algorithm_a=first, algorithm_b=second,
                             n_a=len(a), n_b=len(b), mean_a_s=a.mean(), mean_b_s=b.mean(),
                             median_a_s=a.median(), median_b_s=b.median(), t_test_p=t_p,
                             stars=stats.significance_stars(t_p), mann_whitney_p=u_p))
    return rows


def _curve_figure(group, times, facet, design, out_dir, welch):
    """The paper's Fig. 4 layout: per milestone (10 %, ..., 100 %), notched boxes of the time
    to reach it per algorithm, with the t-test stars between each pair."""
    stem = f"exp2_milestones_{facet_slug(facet)}"
    long = milestone_frame(group, times, design)
    tests = milestone_tests(long, facet, design, welch)
    stars = {(r["milestone_pct"] // 10, r["algorithm_a"], r["algorithm_b"]): r["stars"]
             for r in tests} if len(design.algorithms) > 1 else {}
    fig, ax = new_figure(PRINT_WIDTH_IN * 1.45, 3.1)
    grouped_boxplot(ax, long, "milestone", design.algorithms, stars, value="time_s",
                    x_labels=lambda ks: [f"{10 * k} %" for k in ks])
    ax.set_xlabel(f"Resources {'picked up' if design.milestone_kind == 'pickup' else 'delivered'}")
    ax.set_ylabel("Time to reach the milestone (s)")
    ax.set_title(title_of(facet, group))
    save_figure(fig, out_dir, stem)
    n_missing = int(long["censored"].sum())
    censored = (f" {n_missing} milestone time(s) were not reached and are drawn at the run's "
                "sim_time_s (black ×, censored)." if n_missing else "")
    star_text = (" Brackets: t-test between each pair of algorithms at each milestone "
                 "(*** p<0.001, ** p<0.01, * p<0.05, - n.s.); all p-values in "
                 "exp2_milestone_tests.csv." if stars else "")
    figure = Figure(stem, f"Experiment II (the paper's Fig. 4), {facet_title(facet)}: time to "
                    f"reach each 10 % {design.milestone_kind} milestone (10 %, 20 %, …, 100 %), "
                    "notched box plots per algorithm (notch = 95 % CI of the median)."
                    + star_text + censored)
    return figure, tests


def _paper_setting_note(done):
    setting = {COUNT: paper_values.EXP2_RESOURCE_COUNT, ARENA: paper_values.EXP2_ARENA_SIZE_M,
               ROBOTS: paper_values.PAPER_ROBOTS}
    differing = [f"{k} = {constant_value(done, k)} (paper {v})" for k, v in setting.items()
                 if constant_value(done, k) is not None and constant_value(done, k) != v]
    if not differing:
        return None
    return ("This sweep differs from the paper's Experiment II setting: " + ", ".join(differing)
            + "; the paper's columns are shown for reference only.")


TABLE2_CAPTION = (
    "Duration of the final collection phases (s), as the paper's Table 2: for each run the "
    "difference of its 90 % and 80 % (and 100 % and 90 %) {kind} milestone times, then the MEAN "
    "over the runs that reached both milestones (gpfa_n_*, arpc_n_* of *_n_runs; a run "
    "unfinished at the time limit has no interval). Endgame improvement = (GPFA 90→100 − ARPC "
    "90→100) / GPFA 90→100 × 100 %. paper_* columns: the published Table 2.")


def _left_out_note(table2):
    """A sentence when Table 2's means leave out runs that did not reach a milestone."""
    parts = []
    for prefix in ("gpfa", "arpc"):
        for name in ("80_90", "90_100"):
            missing = int((table2[f"{prefix}_n_runs"] - table2[f"{prefix}_n_{name}"]).sum())
            if missing:
                parts.append(f"{missing} {prefix.upper()} run(s) from the {name.replace('_', '→')} "
                             "mean")
    if not parts:
        return None
    return ("Table 2 leaves out " + ", ".join(parts) + ": those runs did not reach both "
            "milestones before the time limit, and their intervals, longer than any counted, are "
            "missing from the means, which therefore understate the final phase.")
MILESTONE_TESTS_CAPTION = (
    "Per milestone and pair of algorithms: the t-test behind the stars of the milestone "
    "figures (scipy.stats.ttest_ind) and the Mann–Whitney U test, on the time to reach the "
    "milestone (censored at sim_time_s when not reached).")
INTERVALS_CAPTION = (
    "Final-phase intervals per algorithm (s): per-run difference of milestone times, then "
    "mean, median and sd over the n runs that reached both milestones ({kind} milestones).")


def exp2_section(data, done, design, out_dir, welch=True):
    section = Section("Experiment II: milestones and the final collection phase")
    if not design.milestone_kind:
        section.text("The store holds no milestones for this sweep: no milestone curves and "
                     "no Table 2.")
        return section
    if design.milestone_kind == "delivery":
        section.text("No pickup milestones are stored; delivery milestones are used instead.")
    times = run_milestones(data, done, design.milestone_kind)
    notes = []
    tests = []
    for facet, group in cap_facets(facets(done, design.cell_columns), notes, "Experiment II"):
        figure, rows = _curve_figure(group, times, facet, design, out_dir, welch)
        section.add(figure)
        tests += rows
    if len(design.algorithms) > 1:
        section.add(Table("exp2_milestone_tests", MILESTONE_TESTS_CAPTION, pd.DataFrame(tests),
                          max_rows=0))
    intervals = interval_rows(done, times, design)
    section.add(Table("exp2_intervals", INTERVALS_CAPTION.format(kind=design.milestone_kind),
                      intervals))
    table2 = table2_rows(intervals, done, design)
    if table2.empty:
        section.text("Table 2 compares GPFA with ARPC; this sweep runs "
                     f"{', '.join(design.algorithms)}, so it is not computed.")
    else:
        section.add(Table("exp2_table2", TABLE2_CAPTION.format(kind=design.milestone_kind),
                          table2))
        for note in (_left_out_note(table2), _paper_setting_note(done)):
            if note:
                section.text(note)
    for note in notes:
        section.text(note)
    return section
