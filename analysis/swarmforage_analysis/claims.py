"""The paper's claims, checked: every quantitative or qualitative claim of the results section
(§6) of the ARPC paper, its value, ours with a 95 % confidence interval, the criterion and
whether it agrees. Computed for a sweep that runs one of the paper's experiments (Table 1:
16 robots; Exp I: 14 x 14 m, resource counts varied; Exp II: 14 x 14 m, 48 resources; Exp III:
48 random resources, arena sizes varied).

Conventions: the measure is the paper's time to collect 100 % (censored at sim_time_s when not
reached); "faster" / "ahead" means a lower mean with scipy.stats.ttest_ind p < 0.05 (the paper's
test and level); means come with their 95 % t interval, relative differences (%) with a
percentile bootstrap interval (2000 resamples, fixed seed), slopes with linregress's interval.
Verdicts: yes (the claim holds in our runs), partly (its direction holds but not its size or
significance, or some of its parts), no, not checked (the sweep lacks what the claim needs).
"""

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as sps

from swarmforage_analysis import paper_values, stats
from swarmforage_analysis.document import Section, Table
from swarmforage_analysis.labels import DISTRIBUTION_NAMES, algorithm_name
from swarmforage_analysis.model import (ARENA, COUNT, DISTRIBUTION, ROBOTS, constant_value,
                                        milestone_table)

LEVEL = 0.05
YES, PARTLY, NO, NOT_CHECKED = "yes", "partly", "no", "not checked"
VERDICT_ORDER = (YES, PARTLY, NO, NOT_CHECKED)
APPROXIMATELY_PP = 10.0  # "approximately 50 %": within 10 percentage points


@dataclass
class Claim:
    experiment: str
    claim: str          # the paper's words (shortened)
    paper: str          # the paper's value, as text
    ours: str           # our value, as text (with the 95 % CI)
    criterion: str
    verdict: str
    estimate: float = math.nan
    ci_low: float = math.nan
    ci_high: float = math.nan
    paper_value: float = math.nan
    n_runs: int = 0
    sweep: str = ""


# ---- helpers -----------------------------------------------------------------------------------

def _arpc_label(algorithms):
    for label in ("arpc", "arpc (paper)"):
        if label in algorithms:
            return label
    others = [a for a in algorithms if a.startswith("arpc")]
    return others[0] if others else None


def _fmt(value, digits=1, unit=""):
    if value is None or not math.isfinite(value):
        return "–"
    return f"{value:.{digits}f}{unit}"


def _ci(low, high, digits=1):
    if not (math.isfinite(low) and math.isfinite(high)):
        return ""
    return f" [{low:.{digits}f}, {high:.{digits}f}]"


def _with_ci(estimate, low, high, digits=1, unit=""):
    return _fmt(estimate, digits, unit) + _ci(low, high, digits)


def _faster(a, b):
    """a's mean lower than b's with t-test p < LEVEL."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if len(a) < 2 or len(b) < 2:
        return False
    _, p = stats.t_test(a, b)
    return bool(np.mean(a) < np.mean(b) and math.isfinite(p) and p < LEVEL)


def _welch_difference(a, b):
    """(mean(a) - mean(b), 95 % Welch interval)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    if len(a) < 2 or len(b) < 2:
        return math.nan, math.nan, math.nan
    difference = float(a.mean() - b.mean())
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    se = math.sqrt(va + vb)
    if se == 0:
        return difference, difference, difference
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    half = float(sps.t.ppf(0.975, df)) * se
    return difference, difference - half, difference + half


def _relative(numerator_minus, denominator):
    """(mean(x) - mean(y)) / mean(y) * 100 % of samples (x, y) with its bootstrap interval."""
    return stats.bootstrap_interval(stats.relative_difference_pct, [numerator_minus, denominator])


def _improvement(base, arpc):
    """(mean(base) - mean(arpc)) / mean(base) * 100 %: how much faster ARPC is than base."""
    estimate, low, high = _relative(arpc, base)
    return -estimate, -high, -low


def _interval_verdict(paper, estimate, low, high):
    """yes: the paper's value in our interval; partly: same sign; no."""
    if not math.isfinite(estimate):
        return NOT_CHECKED
    if math.isfinite(low) and low <= paper <= high:
        return YES
    return PARTLY if np.sign(paper) == np.sign(estimate) else NO


# ---- which paper experiment ---------------------------------------------------------------------

def paper_experiment(done, design):
    """'I', 'II', 'III' when the sweep runs that experiment's setting (Table 1), else None."""
    if constant_value(done, ROBOTS) not in (None, paper_values.PAPER_ROBOTS) and \
            ROBOTS in done.columns:
        return None
    if design.varies(ROBOTS):
        return None
    if _arpc_label(design.algorithms) is None or "gpfa" not in design.algorithms:
        return None
    arena = constant_value(done, ARENA)
    count = constant_value(done, COUNT)
    if design.varies(COUNT) and not design.varies(ARENA) and arena == paper_values.EXP1_ARENA_SIZE_M:
        return "I"
    if design.varies(ARENA) and not design.varies(COUNT) and \
            count == paper_values.EXP3_RESOURCE_COUNT and \
            constant_value(done, DISTRIBUTION) == paper_values.EXP3_DISTRIBUTION:
        return "III"
    if not design.varies(ARENA) and not design.varies(COUNT) and \
            arena == paper_values.EXP2_ARENA_SIZE_M and count == paper_values.EXP2_RESOURCE_COUNT:
        return "II"
    return None


def _samples(done, algorithm, **cell):
    rows = done[done["algorithm"] == algorithm]
    for column, value in cell.items():
        rows = rows[rows[column] == value]
    return rows["measure_s"].to_numpy(dtype=float)


def _distributions(done):
    if DISTRIBUTION not in done.columns:
        return []
    return [d for d in ("clustered", "powerlaw", "random") if (done[DISTRIBUTION] == d).any()]


# ---- Experiment I -------------------------------------------------------------------------------

def _exp1(done, design):
    arpc = _arpc_label(design.algorithms)
    have_cpfa = "cpfa" in design.algorithms
    counts = sorted(done[COUNT].unique())
    dists = _distributions(done)
    claims = []
    if not have_cpfa:
        return [Claim("I", "ARPC outperforms CPFA and GPFA", "", "", "needs CPFA runs",
                      NOT_CHECKED)]
    wins, cells = 0, 0
    for d in dists:
        for n in counts:
            a, c, g = (_samples(done, x, **{DISTRIBUTION: d, COUNT: n}) for x in (arpc, "cpfa", "gpfa"))
            if len(a) and len(c) and len(g):
                cells += 1
                wins += _faster(a, c) and _faster(a, g)
    paper_cells = len(paper_values.EXP1_RESOURCE_COUNTS) * 3
    verdict = (NOT_CHECKED if cells != paper_cells else
               YES if wins == 8 else PARTLY if abs(wins - 8) <= 2 else NO)
    claims.append(Claim(
        "I", "“The proposed method (green) consistently outperforms the original CPFA (blue) and "
        "GPFA (red) in 8 out of 15 configurations.”", "8 of 15", f"{wins} of {cells}",
        "configurations where ARPC is faster than both CPFA and GPFA (t-test p < 0.05 against "
        "each); yes: 8, partly: 6–10", verdict, wins, paper_value=8, n_runs=len(done)))
    if "clustered" in dists:
        slower, pairs = 0, 0
        for n in counts:
            a = _samples(done, arpc, **{DISTRIBUTION: "clustered", COUNT: n})
            for base in ("cpfa", "gpfa"):
                b = _samples(done, base, **{DISTRIBUTION: "clustered", COUNT: n})
                if len(a) and len(b):
                    pairs += 1
                    slower += _faster(b, a)
        claims.append(Claim(
            "I", "Clustered: “our method either matches or exhibits statistically significant "
            "improvements over CPFA and GPFA across the range of resource quantities.”",
            f"0 of {2 * len(paper_values.EXP1_RESOURCE_COUNTS)} worse",
            f"{slower} of {pairs} worse", "comparisons (N × baseline) where ARPC is "
            "significantly slower (t-test p < 0.05); yes: none", YES if slower == 0 else NO,
            slower, paper_value=0, n_runs=int((done[DISTRIBUTION] == "clustered").sum())))
    if "powerlaw" in dists:
        for n in (64, 80):
            claims.append(_gain_claim(
                done, arpc, {DISTRIBUTION: "powerlaw", COUNT: n}, ("cpfa", "gpfa"),
                f"Powerlaw, N = {n}: “ARPC yields considerable performance gains.”"))
    if "random" in dists:
        comparable, checked = 0, 0
        for n in counts:
            a = _samples(done, arpc, **{DISTRIBUTION: "random", COUNT: n})
            g = _samples(done, "gpfa", **{DISTRIBUTION: "random", COUNT: n})
            if len(a) > 1 and len(g) > 1:
                checked += 1
                _, p = stats.t_test(a, g)
                comparable += not (math.isfinite(p) and p < LEVEL)
        claims.append(Claim(
            "I", "Random: “GPFA and ARPC exhibit comparable performance for most values of N.”",
            "most of 5", f"{comparable} of {checked}", "values of N where GPFA and ARPC do not "
            "differ (t-test p ≥ 0.05); yes: more than half",
            YES if checked and comparable > checked / 2 else NO, comparable,
            n_runs=int((done[DISTRIBUTION] == "random").sum())))
        claims.append(_gain_claim(done, arpc, {DISTRIBUTION: "random", COUNT: 80}, ("gpfa",),
                                  "Random, N = 80: “ARPC demonstrates an improvement” (over "
                                  "GPFA)."))
    return claims


def _gain_claim(done, arpc, cell, baselines, text):
    a = _samples(done, arpc, **cell)
    bases = {b: _samples(done, b, **cell) for b in baselines if b in set(done["algorithm"])}
    bases = {b: v for b, v in bases.items() if len(v)}
    if not len(a) or not bases:
        return Claim("I", text, "gain", "–", "needs these runs", NOT_CHECKED)
    best = min(bases, key=lambda b: np.mean(bases[b]))
    estimate, low, high = _improvement(bases[best], a)
    significant = all(_faster(a, v) for v in bases.values())
    verdict = YES if significant else (PARTLY if estimate > 0 else NO)
    names = " and ".join(algorithm_name(b) for b in bases)
    return Claim("I", text, "ARPC faster", f"{_with_ci(estimate, low, high, 1, ' %')} vs "
                 f"{algorithm_name(best)}", f"ARPC's improvement on the faster of {names} "
                 "(mean time); yes: ARPC faster than each, t-test p < 0.05", verdict,
                 estimate, low, high, n_runs=len(a) + sum(len(v) for v in bases.values()))


# ---- Experiment II ------------------------------------------------------------------------------

def _milestone_times(data, done, design):
    """done.index x k (1..10) pickup milestone times, censored at sim_time_s; and reached mask."""
    kind = design.milestone_kind or "pickup"
    table = milestone_table(data.milestones, kind).reindex(done["run_id"]).set_axis(done.index)
    reached = table.notna()
    filled = table.apply(lambda column: column.fillna(done["sim_time_s"].astype(float)))
    return filled, reached


def _intervals(table, reached, rows, name):
    start, end = (8, 9) if name == "80_90" else (9, 10)
    ok = reached.loc[rows, start] & reached.loc[rows, end]
    return (table.loc[rows, end] - table.loc[rows, start])[ok].to_numpy(dtype=float)


def _final_share(data, done, runs):
    """Per run: share (%) of the time to collect 100 % spent on the final 12 % of resources."""
    pickups = data.pickups
    if pickups is None or pickups.empty:
        return np.array([])
    shares = []
    counts = done.set_index("run_id")[COUNT] if COUNT in done.columns else None
    for run_id, group in pickups[pickups["run_id"].isin(runs)].groupby("run_id"):
        total = int(counts.loc[run_id]) if counts is not None else len(group)
        times = group.sort_values("idx")["time_s"].to_numpy(dtype=float)
        if len(times) < total or total == 0:
            continue  # not all collected: no 100 % time
        at_88 = times[math.ceil(0.88 * total) - 1]
        shares.append((times[-1] - at_88) / times[-1] * 100.0)
    return np.asarray(shares)


def _exp2(data, done, design):
    arpc = _arpc_label(design.algorithms)
    claims = []
    table, reached = _milestone_times(data, done, design)
    dists = _distributions(done) or [None]
    rows_of = {}
    for d in dists:
        for algorithm in design.algorithms:
            mask = done["algorithm"] == algorithm
            if d is not None:
                mask &= done[DISTRIBUTION] == d
            rows_of[(d, algorithm)] = done.index[mask]
    have_cpfa = "cpfa" in design.algorithms

    if have_cpfa:
        cpfa_runs = done.loc[done["algorithm"] == "cpfa", "run_id"]
        shares = _final_share(data, done, set(cpfa_runs))
        mean, low, high = stats.mean_interval(shares)
        verdict = (NOT_CHECKED if not len(shares) else
                   YES if abs(mean - 50.0) <= APPROXIMATELY_PP else NO)
        claims.append(Claim(
            "II", "“CPFA allocates approximately 50 % of its total foraging time to collecting "
            "the final 12 % of the available resources.”", "≈ 50 %",
            _with_ci(mean, low, high, 1, " %"), "share of the time to collect 100 % spent after "
            f"88 % were picked up, mean over the CPFA runs (all distributions); yes: within "
            f"{APPROXIMATELY_PP:.0f} points of 50 %", verdict, mean, low, high, 50.0,
            n_runs=len(shares)))

    def lead(d, k, baselines):
        a = table.loc[rows_of[(d, arpc)], k]
        others = [table.loc[rows_of[(d, b)], k] for b in baselines]
        return all(_faster(a, o) for o in others)

    baselines = [b for b in ("cpfa", "gpfa") if b in design.algorithms]
    from_k = {"clustered": 6, "powerlaw": 6, "random": 8}
    for d in dists:
        if d not in from_k:
            continue
        k0 = from_k[d]
        ahead = [k for k in range(1, 11) if lead(d, k, baselines)]
        first = next((k for k in range(1, 11) if all(j in ahead for j in range(k, 11))), None)
        means = {b: table.loc[rows_of[(d, b)]].mean() for b in baselines}
        arpc_mean = table.loc[rows_of[(d, arpc)]].mean()
        advantage = {k: min(means[b][k] for b in baselines) - arpc_mean[k] for k in range(1, 11)}
        best10 = min(baselines, key=lambda b: means[b][10])
        difference, low, high = _welch_difference(table.loc[rows_of[(d, best10)], 10],
                                                  table.loc[rows_of[(d, arpc)], 10])
        holds = all(k in ahead for k in range(k0, 11))
        grows = advantage[10] > advantage[k0]
        if d == "random":
            text = ("Random: “our algorithm begins to outperform the baseline once 80 % of the "
                    "resources have been collected.”")
            verdict = YES if holds else (PARTLY if advantage[10] > 0 else NO)
            criterion = ("ARPC ahead of CPFA and GPFA (t-test p < 0.05) at 80, 90 and 100 %; "
                         "ours: advantage at 100 % over the faster baseline")
        else:
            text = (f"{DISTRIBUTION_NAMES[d]}: “beginning at the point where 60 % of the resources "
                    "have been collected, the proposed algorithm exhibits a substantial "
                    "performance advantage that increases as the number of remaining resources "
                    "decreases.”")
            verdict = YES if holds and grows else (PARTLY if advantage[10] > 0 else NO)
            criterion = ("ARPC ahead of CPFA and GPFA (t-test p < 0.05) at every milestone from "
                         "60 % on, and its lead at 100 % larger than at 60 %; ours: lead at 100 % "
                         "over the faster baseline")
        first_text = f"ahead from {10 * first} %" if first else "never ahead of both to the end"
        claims.append(Claim(
            "II", text, f"from {10 * k0} %", f"{first_text}; lead at {10 * k0} %: "
            f"{_fmt(advantage[k0], 0, ' s')}, at 100 %: {_with_ci(difference, low, high, 0, ' s')}",
            criterion, verdict, difference, low, high, n_runs=sum(
                len(rows_of[(d, x)]) for x in baselines + [arpc])))

    # Table 2 and the endgame improvement.
    for d in dists:
        published = paper_values.TABLE2.get(str(d))
        if published is None or ("gpfa" not in design.algorithms):
            continue
        name = DISTRIBUTION_NAMES.get(d, d)
        for algorithm, label in (("gpfa", "gpfa"), (arpc, "arpc")):
            for interval, shown in (("80_90", "80→90 %"), ("90_100", "90→100 %")):
                values = _intervals(table, reached, rows_of[(d, algorithm)], interval)
                mean, low, high = stats.mean_interval(values)
                paper = published[f"{label}_{interval}"]
                left_out = len(rows_of[(d, algorithm)]) - len(values)
                note = f"; {left_out} run(s) without the interval left out" if left_out else ""
                claims.append(Claim(
                    "II", f"Table 2, {name}: {algorithm_name(label)} {shown} (s)",
                    f"{paper:.1f} s", _with_ci(mean, low, high, 1, " s"),
                    "mean duration over the runs that reached both milestones; yes: the paper's "
                    "value in our 95 % CI" + note,
                    YES if math.isfinite(low) and low <= paper <= high else
                    (NOT_CHECKED if not len(values) else NO), mean, low, high, paper,
                    n_runs=len(values)))
        gpfa_b = _intervals(table, reached, rows_of[(d, "gpfa")], "90_100")
        arpc_b = _intervals(table, reached, rows_of[(d, arpc)], "90_100")
        estimate, low, high = _improvement(gpfa_b, arpc_b)
        paper = published["endgame_pct"]
        claims.append(Claim(
            "II", f"Table 2, {name}: endgame improvement (GPFA 90→100 − ARPC 90→100) / GPFA "
            "90→100" + ("; “ARPC performed 32 % worse than GPFA”" if d == "powerlaw" else
                        "; “ARPC improved on GPFA by 13 %”" if d == "clustered" else
                        "; “ARPC outperforms GPFA … by 22 %”"),
            f"{paper:+.2f} %", _with_ci(estimate, low, high, 1, " %"),
            "of the mean 90→100 % durations, bootstrap CI; yes: the paper's value in our CI, "
            "partly: same sign", _interval_verdict(paper, estimate, low, high), estimate, low,
            high, paper, n_runs=len(gpfa_b) + len(arpc_b)))
    if have_cpfa:
        claims += _interval_b_claims(table, reached, rows_of, arpc, dists)
        claims += _stage_claims(table, rows_of, arpc, dists)
        claims += _quoted_gpfa_claims(table, reached, rows_of, dists)
    return claims


def _relative_claim(text, paper, x, y, what, n_runs):
    """(mean(x) - mean(y)) / mean(y) as a claim with the paper's value."""
    estimate, low, high = _relative(x, y)
    return Claim("II", text, f"{paper:+.2f} %" if abs(paper) < 1 else f"{paper:+.0f} %",
                 _with_ci(estimate, low, high, 1, " %"), what + "; yes: the paper's value in "
                 "our bootstrap CI, partly: same sign", _interval_verdict(paper, estimate, low,
                                                                          high),
                 estimate, low, high, paper, n_runs=n_runs)


def _interval_b_claims(table, reached, rows_of, arpc, dists):
    claims = []
    b = {(d, x): _intervals(table, reached, rows_of[(d, x)], "90_100")
         for d in dists for x in ("cpfa", "gpfa", arpc) if (d, x) in rows_of}
    if "clustered" in dists:
        g, c, a = b[("clustered", "gpfa")], b[("clustered", "cpfa")], b[("clustered", arpc)]
        claims.append(_relative_claim(
            "Clustered: “GPFA performed 15 % worse than CPFA” (90→100 %, as Table 2's 13 %)", 15.0,
            g, c, "(GPFA − CPFA) / CPFA of the mean 90→100 % durations", len(g) + len(c)))
        claims.append(_relative_claim(
            "Clustered: ARPC “was 0.03 % below CPFA” (90→100 %)", 0.03, a, c,
            "(ARPC − CPFA) / CPFA of the mean 90→100 % durations", len(a) + len(c)))
    if "powerlaw" in dists:
        a, c = b[("powerlaw", arpc)], b[("powerlaw", "cpfa")]
        estimate, low, high = _improvement(c, a)
        claims.append(Claim(
            "II", "Powerlaw: ARPC “still 15 % better than CPFA” (90→100 %)", "+15 %",
            _with_ci(estimate, low, high, 1, " %"), "(CPFA − ARPC) / CPFA of the mean 90→100 % "
            "durations; yes: the paper's value in our bootstrap CI, partly: same sign",
            _interval_verdict(15.0, estimate, low, high), estimate, low, high, 15.0,
            n_runs=len(a) + len(c)))
    if "random" in dists:
        a, c = b[("random", arpc)], b[("random", "cpfa")]
        estimate, low, high = _improvement(c, a)
        claims.append(Claim(
            "II", "Random: “In the late stage, ARPC outperforms … CPFA by 60 %” (90→100 %)",
            "+60 %", _with_ci(estimate, low, high, 1, " %"), "(CPFA − ARPC) / CPFA of the mean "
            "90→100 % durations; yes: the paper's value in our bootstrap CI, partly: same sign",
            _interval_verdict(60.0, estimate, low, high), estimate, low, high, 60.0,
            n_runs=len(a) + len(c)))
    return claims


def _stage_claims(table, rows_of, arpc, dists):
    claims = []
    if "clustered" in dists:
        a = table.loc[rows_of[("clustered", arpc)]]
        c = table.loc[rows_of[("clustered", "cpfa")]]
        g = table.loc[rows_of[("clustered", "gpfa")]]
        lower = sum(a[k].mean() < min(c[k].mean(), g[k].mean()) for k in range(1, 11))
        significant = sum(_faster(a[k], c[k]) and _faster(a[k], g[k]) for k in range(1, 11))
        claims.append(Claim(
            "II", "Clustered: “ARPC nonetheless outperformed both algorithms at all stages.”",
            "10 of 10", f"{lower} of 10 ({significant} significant)", "milestones (10 %, …, "
            "100 %) where ARPC's mean time is below CPFA's and GPFA's; yes: all 10, partly: "
            "at least 6", YES if lower == 10 else PARTLY if lower >= 6 else NO, lower,
            paper_value=10, n_runs=len(a) + len(c) + len(g)))
    if "powerlaw" in dists:
        a = table.loc[rows_of[("powerlaw", arpc)]]
        g = table.loc[rows_of[("powerlaw", "gpfa")]]
        behind = sum(a[k].mean() > g[k].mean() for k in range(1, 5))
        claims.append(Claim(
            "II", "Powerlaw: “ARPC's marked decline occurs early (10 %–40 % completion)” (behind "
            "GPFA)", "4 of 4", f"{behind} of 4", "milestones 10–40 % where ARPC's mean time is "
            "above GPFA's; yes: all 4, partly: 2 or 3", YES if behind == 4 else PARTLY
            if behind >= 2 else NO, behind, paper_value=4, n_runs=len(a) + len(g)))
    return claims


def _quoted_gpfa_claims(table, reached, rows_of, dists):
    claims = []
    for interval, shown, paper in (("80_90", "80→90 %", 49.0), ("90_100", "90→100 %", 35.0)):
        c = np.concatenate([_intervals(table, reached, rows_of[(d, "cpfa")], interval)
                            for d in dists])
        g = np.concatenate([_intervals(table, reached, rows_of[(d, "gpfa")], interval)
                            for d in dists])
        estimate, low, high = _improvement(c, g)
        claims.append(Claim(
            "II", f"Quoted from the GPFA paper: GPFA's “{paper:.0f} % improvement over CPFA” in "
            f"{shown}", f"+{paper:.0f} %", _with_ci(estimate, low, high, 1, " %"),
            f"(CPFA − GPFA) / CPFA of the mean {shown} durations over the Exp II distributions; "
            "yes: the paper's value in our bootstrap CI, partly: same sign",
            _interval_verdict(paper, estimate, low, high), estimate, low, high, paper,
            n_runs=len(c) + len(g)))
    return claims


# ---- Experiment III -----------------------------------------------------------------------------

def _exp3(done, design):
    arpc = _arpc_label(design.algorithms)
    step = paper_values.EXP3_STEP_M
    fits = {a: stats.ols_fit(done.loc[done["algorithm"] == a, ARENA],
                             done.loc[done["algorithm"] == a, "measure_s"])
            for a in design.algorithms}
    claims = []
    increasing = [a for a, f in fits.items() if math.isfinite(f.ci_low) and f.ci_low > 0]
    sizes = sorted(done[ARENA].unique())
    monotone = [a for a in design.algorithms
                if np.all(np.diff(done[done["algorithm"] == a].groupby(ARENA)["measure_s"].mean()
                                  .reindex(sizes).to_numpy()) > 0)]
    claims.append(Claim(
        "III", "“All methods exhibit increasing completion times as the arena grows.”",
        "all 3", f"{len(increasing)} of {len(fits)} (means rising at every step: "
        f"{len(monotone)})", "algorithms whose slope's 95 % CI is above 0", YES
        if len(increasing) == len(fits) else PARTLY if increasing else NO, len(increasing),
        n_runs=len(done)))
    for label, key in ((arpc, "arpc"), ("gpfa", "gpfa")):
        fit = fits.get(label)
        paper = paper_values.EXP3_SLOPE_PER_2M_STEP_S[key]
        if fit is None or not math.isfinite(fit.slope):
            claims.append(Claim("III", f"{algorithm_name(key)} slope", f"{paper:.0f} s", "–",
                                "needs two arena sizes", NOT_CHECKED))
            continue
        estimate, low, high = fit.slope * step, fit.ci_low * step, fit.ci_high * step
        claims.append(Claim(
            "III", f"“{algorithm_name(key)} requires on average an additional {paper:.0f} seconds "
            "for each 2×2 m increase in arena size.”", f"{paper:.0f} s",
            _with_ci(estimate, low, high, 0, " s"), "linregress slope over all runs × 2 m, 95 % "
            "CI; yes: the paper's value in our CI, partly: within ±25 %",
            YES if low <= paper <= high else PARTLY if abs(estimate - paper) <= 0.25 * paper
            else NO, estimate, low, high, paper, n_runs=fit.n))
    if arpc in fits and "gpfa" in fits:
        difference, low, high = stats.slope_difference(fits[arpc], fits["gpfa"])
        paper = (paper_values.EXP3_SLOPE_PER_2M_STEP_S["arpc"]
                 - paper_values.EXP3_SLOPE_PER_2M_STEP_S["gpfa"])
        claims.append(Claim(
            "III", "ARPC's slope below GPFA's, “indicating improved scaling efficiency.”",
            f"{paper:.0f} s", _with_ci(difference * step, low * step, high * step, 0, " s"),
            "ARPC − GPFA slope per 2×2 m step, 95 % CI; yes: CI below 0, partly: below 0 but "
            "the CI includes 0", YES if high < 0 else PARTLY if difference < 0 else NO,
            difference * step, low * step, high * step, paper,
            n_runs=fits[arpc].n + fits["gpfa"].n))
    if "cpfa" in fits and len(fits) > 1:
        others = [a for a in fits if a != "cpfa" and math.isfinite(fits[a].slope)]
        if others and math.isfinite(fits["cpfa"].slope):
            steepest = max(others, key=lambda a: fits[a].slope)
            difference, low, high = stats.slope_difference(fits["cpfa"], fits[steepest])
            claims.append(Claim(
                "III", "“CPFA degrades most sharply.”", "CPFA steepest",
                _with_ci(difference * step, low * step, high * step, 0, " s") +
                f" vs {algorithm_name(steepest)}", "CPFA's slope minus the steepest other slope "
                "per 2×2 m step; yes: CI above 0, partly: above 0 but the CI includes 0",
                YES if low > 0 else PARTLY if difference > 0 else NO, difference * step,
                low * step, high * step, n_runs=fits["cpfa"].n + fits[steepest].n))
    if len(sizes) >= 2:
        def spread(size):
            means = done[done[ARENA] == size].groupby("algorithm")["measure_s"].mean()
            return float((means.max() - means.min()) / means.min() * 100.0)
        small, large = spread(sizes[0]), spread(sizes[-1])
        claims.append(Claim(
            "III", "“In the smallest arena (8 × 8) … limiting the opportunity for any exploration "
            "policy to differentiate itself.”", "smaller spread at 8 m",
            f"{small:.0f} % at {sizes[0]:g} m, {large:.0f} % at {sizes[-1]:g} m",
            "spread of the algorithms' mean times, (max − min) / min, smallest vs largest arena; "
            "yes: smaller in the smallest", YES if small < large else NO, small, n_runs=len(done)))
    return claims


def sweep_claims(data, done, design):
    """The claims of the paper experiment this sweep runs ([] if it runs none)."""
    if done.empty:
        return []
    experiment = paper_experiment(done, design)
    if experiment is None:
        return []
    claims = {"I": _exp1, "III": _exp3}.get(experiment)
    result = claims(done, design) if claims else _exp2(data, done, design)
    for claim in result:
        claim.sweep = data.info.name
    return result


CAPTION = (
    "Each claim of the paper's results section (§6), the paper's value, ours (95 % CI) and "
    "whether it agrees. Faster / ahead = lower mean time with scipy.stats.ttest_ind p < 0.05 "
    "(the paper's test); times to 100 % censored at sim_time_s when not reached; relative "
    "differences with percentile bootstrap CIs (2000 resamples); slopes from "
    "scipy.stats.linregress. Full precision in paper_claims.csv.")


def claims_section(claims, sweep_names):
    frame = pd.DataFrame([c.__dict__ for c in claims])
    display = pd.DataFrame({
        "Exp.": frame["experiment"], "Claim (paper §6)": frame["claim"],
        "Paper": frame["paper"], "Ours (95 % CI)": frame["ours"],
        "Criterion": frame["criterion"], "Agrees": frame["verdict"]})
    counts = {v: int((frame["verdict"] == v).sum()) for v in VERDICT_ORDER}
    section = Section("The paper's claims, checked")
    section.text(f"{len(claims)} claims: {counts[YES]} reproduce, {counts[PARTLY]} partly, "
                 f"{counts[NO]} do not, {counts[NOT_CHECKED]} not checked (sweep"
                 f"{'s' if len(sweep_names) > 1 else ''} {', '.join(sweep_names)}).")
    section.add(Table("paper_claims", CAPTION, frame, display=display, css_class="claims",
                      row_classes=[v.replace(" ", "-") for v in frame["verdict"]],
                      max_rows=None))
    return section
