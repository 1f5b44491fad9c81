"""Tables of GPFA against the paper from the stores scripts/measure_gpfa.sh writes.

usage: /usr/bin/python3 scripts/gpfa_tables.py OUT_DIR

Reads OUT_DIR/exp{1,2,3}.sqlite (defaults) and OUT_DIR/exp{1,2,3}-grid1m.sqlite (the former 1 m
grid) and prints, as Markdown:
  - Table 2: GPFA's mean 80->90 % and 90->100 % pickup intervals (milestones 90 % - 80 % and
    100 % - 90 %, mean over the runs that reached both; n given) and the endgame improvement
    (GPFA - ARPC) / GPFA of the 90->100 % means, next to the paper's;
  - Exp III: OLS slope of completion_s on the arena side, per 2 x 2 m step (2 x slope per m),
    over every run, unfinished runs counted at the time limit;
  - Exp I: GPFA vs CPFA per cell: mean completion_s (unfinished at the time limit), Welch's
    t-test (scipy.stats.ttest_ind, equal_var=False) with the paper's stars;
  - unfinished runs (completion_s NULL) per store and algorithm.
"""

import os
import sqlite3
import sys

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "analysis"))
from swarmforage_analysis import paper_values, stats  # noqa: E402

ALGORITHM, DISTRIBUTION = "swarm.algorithm", "resources.distribution"
COUNT, ARENA = "resources.count", "arena.size_m"
READINGS = (("3x3 cells over the arena (default)", ""), ("former 1 m grid", "-grid1m"))


def load(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    runs = pd.read_sql_query("SELECT * FROM runs WHERE status = 'done'", db)
    milestones = pd.read_sql_query(
        "SELECT run_id, fraction, time_s FROM milestones WHERE kind = 'pickup'", db)
    db.close()
    milestones["k"] = np.rint(milestones["fraction"].astype(float) * 10).astype(int)
    table = milestones.pivot_table(index="run_id", columns="k", values="time_s", aggfunc="first")
    for k in (8, 9, 10):
        runs[f"m{k}"] = runs["run_id"].map(table[k] if k in table else pd.Series(dtype=float))
    runs["time_s"] = runs["completion_s"].astype(float).fillna(runs["run.max_time_s"].astype(float))
    runs["unfinished"] = runs["completion_s"].isna()
    return runs


def interval(runs, start, end):
    d = (runs[f"m{end}"] - runs[f"m{start}"]).dropna()
    return d.mean(), len(d)


def table2(runs):
    print("| layout | GPFA 80→90 (n) | paper | GPFA 90→100 (n) | paper | ARPC 90→100 | endgame | paper |")
    print("|---|---|---|---|---|---|---|---|")
    for distribution, published in paper_values.TABLE2.items():
        cell = runs[runs[DISTRIBUTION] == distribution]
        g = cell[cell[ALGORITHM] == "gpfa"]
        a = cell[cell[ALGORITHM] == "arpc"]
        g89, n89 = interval(g, 8, 9)
        g90, n90 = interval(g, 9, 10)
        a90, _ = interval(a, 9, 10)
        endgame = stats.endgame_improvement_pct(g90, a90)
        print(f"| {distribution} | {g89:.1f} ({n89}/{len(g)}) | {published['gpfa_80_90']} | "
              f"{g90:.1f} ({n90}/{len(g)}) | {published['gpfa_90_100']} | {a90:.1f} | "
              f"{endgame:+.2f} % | {published['endgame_pct']:+.2f} % |")


def exp3(runs):
    cells = []
    for algorithm in ("cpfa", "gpfa", "arpc"):
        r = runs[runs[ALGORITHM] == algorithm]
        fit = stats.ols_fit(r[ARENA], r["time_s"])
        means = r.groupby(ARENA)["time_s"].mean()
        published = paper_values.EXP3_SLOPE_PER_2M_STEP_S.get(algorithm)
        cells.append(f"{algorithm.upper()} {fit.slope * paper_values.EXP3_STEP_M:.0f} s "
                     f"(95 % CI {fit.ci_low * 2:.0f}–{fit.ci_high * 2:.0f}; means "
                     + " / ".join(f"{m:.0f}" for m in means)
                     + (f"; paper {published:.0f}" if published else "") + ")")
    print("Exp III slope per 2×2 m step (means at 8/10/12/14/16 m): " + "; ".join(cells))


def exp1(runs):
    print("| layout | N | CPFA mean | GPFA mean | GPFA vs CPFA | Welch p | stars |")
    print("|---|---|---|---|---|---|---|")
    faster = slower = 0
    for (distribution, count), cell in runs.groupby([DISTRIBUTION, COUNT]):
        c = cell[cell[ALGORITHM] == "cpfa"]["time_s"]
        g = cell[cell[ALGORITHM] == "gpfa"]["time_s"]
        _, p = stats.t_test(g, c, welch=True)
        change = (g.mean() - c.mean()) / c.mean() * 100.0
        stars = stats.significance_stars(p)
        if stars not in ("-", "n/a"):
            faster += change < 0
            slower += change > 0
        print(f"| {distribution} | {count} | {c.mean():.0f} | {g.mean():.0f} | {change:+.1f} % | "
              f"{p:.2g} | {stars} |")
    print(f"\nSignificant (p < 0.05): GPFA faster in {faster}, slower in {slower} of 15 cells.")


def unfinished(stores):
    print("Unfinished at the time limit (completion_s NULL), runs per algorithm:")
    for name, runs in stores:
        counts = runs.groupby(ALGORITHM)["unfinished"].agg(["sum", "count"])
        print(f"  {name}: " + ", ".join(f"{a} {int(r['sum'])}/{int(r['count'])}"
                                        for a, r in counts.iterrows()))


def main(out):
    for title, suffix in READINGS:
        stores = [(f"exp{k}{suffix}", load(os.path.join(out, f"exp{k}{suffix}.sqlite")))
                  for k in (1, 2, 3)]
        print(f"\n## GPFA, {title}\n")
        print("Table 2 (Exp II, 48 resources, 14 × 14 m; pickup milestones, means):\n")
        table2(stores[1][1])
        print()
        exp3(stores[2][1])
        print("\nExp I (completion_s, unfinished at 8000 s):\n")
        exp1(stores[0][1])
        print()
        unfinished(stores)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
