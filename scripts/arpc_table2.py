#!/usr/bin/python3
"""ARPC's final collection phase beside the paper's Table 2, from a result store.

For every cell of the newest (or the named) sweep: the number of runs, the median time of the
last pickup (runs that picked up every resource), and the MEAN 80->90 % and 90->100 % pickup
intervals (per run: milestone 9 - milestone 8 and 10 - 9, then the mean over the runs that
reached both), as the paper computes Table 2, with the standard error of each mean. The paper's
ARPC columns are printed beside them.

Re-run after any change to the physics or the controllers (docs/fidelity.md, ARPC "Measured"):
    build/swarmforage sweep experiments/arpc_variants.toml --db arpc-variants.sqlite -j 2
    scripts/arpc_table2.py arpc-variants.sqlite [--sweep NAME]
Only the standard library is used.
"""

import argparse
import json
import sqlite3
import statistics
import sys

# Table 2 of the ARPC paper (ARPC columns, seconds): 80->90 %, 90->100 %.
PAPER_TABLE2 = {"clustered": (269.3, 593.8), "powerlaw": (276.9, 1021.1),
                "random": (284.0, 703.7)}


def newest_sweep(db, name):
    query = "SELECT sweep_id, name, axes FROM sweeps"
    rows = db.execute(query + (" WHERE name = ?" if name else ""), (name,) if name else ())
    rows = rows.fetchall()
    if not rows:
        sys.exit(f"no sweep{' named ' + name if name else ''} in the store")
    sweep_id, sweep_name, axes = max(rows)
    return sweep_id, sweep_name, list(json.loads(axes))


def milestones(db, run_id):
    rows = db.execute("SELECT fraction, time_s FROM milestones WHERE run_id = ? AND "
                      "kind = 'pickup'", (run_id,)).fetchall()
    return {round(fraction * 10): time_s for fraction, time_s in rows}


def cell_rows(db, sweep_id, axes):
    columns = ", ".join(f'"{a}"' for a in axes)
    # Every configuration key is a column; picked_up == resources.count: all were found.
    query = (f'SELECT run_id, "resources.count", picked_up, last_pickup_s, {columns} FROM runs '
             "WHERE sweep_id = ? AND status = 'done'")
    cells = {}
    for run_id, count, picked_up, last_pickup_s, *key in db.execute(query, (sweep_id,)):
        cells.setdefault(tuple(key), []).append((run_id, count, picked_up, last_pickup_s))
    return cells


def mean_and_se(values):
    """Mean and its standard error (sd / sqrt(n)); NaN where undefined."""
    if len(values) < 2:
        return (values[0] if values else float("nan")), float("nan")
    return statistics.fmean(values), statistics.stdev(values) / len(values) ** 0.5


def summarise(db, runs):
    last = [t for _, count, picked, t in runs if picked == count and t is not None]
    a, b = [], []
    for run_id, *_ in runs:
        m = milestones(db, run_id)
        if m.get(8) is not None and m.get(9) is not None:
            a.append(m[9] - m[8])
        if m.get(9) is not None and m.get(10) is not None:
            b.append(m[10] - m[9])
    median_last = statistics.median(last) if last else float("nan")
    return len(runs), len(last), median_last, mean_and_se(a), mean_and_se(b)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store")
    parser.add_argument("--sweep", help="sweep name (default: the newest sweep)")
    args = parser.parse_args()
    db = sqlite3.connect(f"file:{args.store}?mode=ro", uri=True)
    sweep_id, name, axes = newest_sweep(db, args.sweep)
    print(f"sweep {name} (id {sweep_id}); median last pickup over runs that picked up all; "
          "interval means over runs that reached both milestones; paper = Table 2 (ARPC)\n")
    print("| " + " | ".join(axes) + " | runs (all found) | median last pickup (s) "
          "| 80→90 mean ± se (s) | paper | 90→100 mean ± se (s) | paper |")
    print("|" + "---|" * (len(axes) + 6))
    for key, runs in sorted(cell_rows(db, sweep_id, axes).items()):
        n, n_all, last, a, b = summarise(db, runs)
        cell = dict(zip(axes, key))
        paper = PAPER_TABLE2.get(cell.get("resources.distribution"), (float("nan"),) * 2)
        print("| " + " | ".join(str(k) for k in key) +
              f" | {n} ({n_all}) | {last:.1f} | {a[0]:.1f} ± {a[1]:.1f} | {paper[0]} "
              f"| {b[0]:.1f} ± {b[1]:.1f} | {paper[1]} |")


if __name__ == "__main__":
    main()
