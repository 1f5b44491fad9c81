#!/bin/bash
# Several processes on one store (docs/sweeps.md "Several processes on one store"):
#  1. three sweeps started at once on a new store make one sweep row and compute every run
#     once (the runs are claimed in the store), and the store equals a single sweep's;
#  2. two processes resuming a half-done sweep share the remaining runs;
#  3. one of two sweeps killed with -9: the other takes over its claimed runs and finishes;
#  4. racing to create a store (journal_mode=WAL) is never reported as "not an SQLite
#     database";
#  5. export while a sweep writes: every export is one consistent snapshot;
#  6. two evolutions of one file on one new store: one evolution row, each generation once,
#     the second waits for the first and prints the same best genome.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# About 25 ms per run: long enough for the processes to overlap.
cat > shared.toml <<'TOML'
[swarm]
robots = 16
[arena]
size_m = 14
[resources]
count = 32
[run]
max_time_s = 8000
[sweep]
name = "shared"
seed = 31
replicates = 8
[sweep.axes]
"resources.distribution" = ["clustered", "powerlaw", "random"]
TOML
total=24

# now_runs LOG...: the runs each process computed ("(N now, ...)" of its summary), summed.
now_runs() { cat "$@" | grep -oE '\(([0-9]+) now' | grep -oE '[0-9]+' | awk '{s += $1} END {print s + 0}'; }
# sound DB: one sweep row, no run twice, every run whole, no claim left.
sound() {
  whole_runs "$1"
  [ "$(query "$1" "SELECT COUNT(*) FROM sweeps")" = 1 ] || fail "$1: more than one sweep row"
  [ "$(query "$1" "SELECT COUNT(*) FROM (SELECT 1 FROM runs GROUP BY sweep_id, run_index HAVING COUNT(*) > 1)")" = 0 ] ||
    fail "$1: a run stored twice"
  [ "$(query "$1" "SELECT COUNT(*) FROM claims")" = 0 ] || fail "$1: claims left behind"
}

"$bin" sweep shared.toml --db reference.sqlite --jobs 1 --quiet 2> reference.log ||
  { cat reference.log; fail "reference sweep"; }

# --- 1. three sweeps at once on a new store ------------------------------------------------------
pids=()
for i in 1 2 3; do
  "$bin" sweep shared.toml --db together.sqlite --jobs 1 2> "together$i.log" &
  pids+=($!)
done
for i in 0 1 2; do
  wait "${pids[$i]}" || { cat together*.log; fail "concurrent sweep $((i + 1)) failed"; }
done
grep -h "not an SQLite database\|locked" together*.log && fail "a process lost the race to create the store"
grep -q "shared: $total/$total runs done" together1.log || { cat together1.log; fail "no summary"; }
sound together.sqlite
same_store reference.sqlite together.sqlite "three concurrent sweeps"
computed=$(now_runs together*.log)
[ "$computed" = "$total" ] || { cat together*.log; fail "the three sweeps computed $computed runs, not $total"; }
echo "ok: three sweeps at once: one sweep row, $total runs computed once, store as a single sweep's"

# --- 2. two processes resuming one sweep ---------------------------------------------------------
"$bin" sweep shared.toml --db resumed.sqlite --jobs 1 2> first.log &
pid=$!
wait_stored first.log "$total" 6
kill -INT "$pid"
wait "$pid" || true
kept=$(query resumed.sqlite "SELECT COUNT(*) FROM runs")
[ "$kept" -lt "$total" ] || fail "the interrupted sweep had finished"
"$bin" sweep shared.toml --db resumed.sqlite --jobs 1 2> resume1.log &
a=$!
"$bin" sweep shared.toml --db resumed.sqlite --jobs 1 2> resume2.log &
b=$!
wait "$a" && wait "$b" || { cat resume*.log; fail "a resuming sweep failed"; }
sound resumed.sqlite
same_store reference.sqlite resumed.sqlite "two resuming sweeps"
computed=$(now_runs resume1.log resume2.log)
[ "$computed" = $((total - kept)) ] ||
  { cat resume*.log; fail "the resumes computed $computed runs, $((total - kept)) were left"; }
echo "ok: two resuming sweeps shared the $((total - kept)) remaining runs"

# --- 3. one of two sweeps killed: the other takes its runs over ----------------------------------
"$bin" sweep shared.toml --db killed.sqlite --jobs 1 2> victim.log &
victim=$!
wait_stored victim.log "$total" 3
"$bin" sweep shared.toml --db killed.sqlite --jobs 1 2> survivor.log &
survivor=$!
sleep 0.3
kill -9 "$victim"
wait "$victim" 2> /dev/null || true
wait "$survivor" || { cat survivor.log; fail "the surviving sweep failed"; }
grep -q "shared: $total/$total runs done" survivor.log || { cat survivor.log; fail "survivor did not finish"; }
sound killed.sqlite
same_store reference.sqlite killed.sqlite "kill -9 of one of two sweeps"
echo "ok: a killed sweep's claimed runs were taken over by the other process"

# --- 4. racing to create a store -----------------------------------------------------------------
cat > tiny.toml <<'TOML'
[swarm]
robots = 2
[arena]
size_m = 4
[resources]
count = 2
[run]
max_time_s = 5
[sweep]
name = "tiny"
replicates = 2
TOML
for round in 1 2 3 4 5 6; do
  pids=()
  for i in 1 2 3 4; do
    "$bin" sweep tiny.toml --db "race$round.sqlite" --jobs 1 --quiet 2> "race$round-$i.log" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || { cat race"$round"-*.log; fail "race $round: a sweep failed"; }; done
  [ "$(query "race$round.sqlite" "SELECT COUNT(*) FROM sweeps")" = 1 ] || fail "race $round: sweep rows"
  [ "$(query "race$round.sqlite" "SELECT COUNT(*) FROM runs")" = 2 ] || fail "race $round: runs"
done
echo "ok: 6 rounds of 4 processes creating one store: no error, one sweep, each run once"

# --- 5. export while a sweep writes: every export is one snapshot -----------------------------------
"$bin" sweep shared.toml --db live.sqlite --jobs 2 --replicates 30 2> live.log &
writer=$!
wait_stored live.log 90 5
exports=0
while kill -0 "$writer" 2> /dev/null && [ "$exports" -lt 15 ]; do
  rm -rf live_csv
  "$bin" export live.sqlite --csv live_csv > /dev/null || fail "export during the sweep"
  /usr/bin/python3 - live_csv <<'PY' || fail "export $exports mixed two states of the store"
import csv, sys
from collections import Counter
def rows(name):
    with open(f"{sys.argv[1]}/{name}.csv", newline="") as handle:
        return list(csv.DictReader(handle))
runs = {r["run_id"]: r for r in rows("runs")}
milestones = Counter(r["run_id"] for r in rows("milestones"))
pickups = Counter(r["run_id"] for r in rows("pickups"))
assert set(milestones) <= set(runs), "milestones of runs missing from runs.csv"
assert set(pickups) <= set(runs), "pickups of runs missing from runs.csv"
for run_id, run in runs.items():
    assert milestones[run_id] == 20, f"run {run_id}: {milestones[run_id]} milestones"
    assert pickups[run_id] == int(run["picked_up"]), f"run {run_id}: pickups"
PY
  exports=$((exports + 1))
done
wait "$writer" || { cat live.log; fail "the sweep exported from failed"; }
[ "$exports" -ge 3 ] || fail "only $exports exports ran during the sweep"
echo "ok: $exports exports during a sweep, each one consistent snapshot"

# --- 6. two evolutions on one new store ----------------------------------------------------------
evolve=(evolve "$root/experiments/evolve/toy.toml" --generations 4 --trials 2 --jobs 1)
"$bin" "${evolve[@]}" --db evolve_ref.sqlite > best_ref.toml 2> /dev/null || fail "reference evolution"
"$bin" "${evolve[@]}" --db evolve.sqlite > best1.toml 2> evolve1.log &
a=$!
"$bin" "${evolve[@]}" --db evolve.sqlite > best2.toml 2> evolve2.log &
b=$!
wait "$a" && wait "$b" || { cat evolve*.log; fail "a concurrent evolution failed"; }
[ "$(query evolve.sqlite "SELECT COUNT(*) FROM evolutions")" = 1 ] || fail "two evolution rows"
[ "$(query evolve.sqlite "SELECT COUNT(*) FROM generations")" = 4 ] || fail "generations stored twice?"
[ "$(query evolve.sqlite "SELECT COUNT(*) FROM evolution_claims")" = 0 ] || fail "evolution claim left"
cmp best_ref.toml best1.toml && cmp best_ref.toml best2.toml || fail "the best genomes differ"
grep -q "waiting: another swarmforage process" evolve1.log evolve2.log ||
  { cat evolve*.log; fail "neither evolution waited for the other"; }
same_store evolve_ref.sqlite evolve.sqlite "two concurrent evolutions" "${evolve_tables[@]:1}"
echo "PASS: concurrent sweeps share runs, a killed one's runs are taken over, concurrent" \
  "evolutions compute each generation once"
