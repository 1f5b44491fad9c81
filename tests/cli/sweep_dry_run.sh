#!/bin/bash
# `swarmforage sweep --dry-run`: prints the run matrix, the runs already stored and the work
# left, and writes nothing (no new store, no change to an existing one).
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

write_tiny_sweep tiny.toml

# No store yet: the whole matrix is to run, and no file appears.
"$bin" sweep tiny.toml --db s.sqlite --dry-run > plan.txt 2> plan.err || { cat plan.err; fail "dry run failed"; }
[ ! -s plan.err ] || { cat plan.err; fail "dry run wrote to stderr"; }
[ ! -e s.sqlite ] && [ ! -e s.sqlite-wal ] || fail "dry run created the store"
grep -q "tiny: 2 cells x 3 replicates = 6 runs" plan.txt || { cat plan.txt; fail "no matrix size"; }
grep -q "cell 0: resources.count=3, swarm.algorithm=cpfa" plan.txt || { cat plan.txt; fail "cell 0 not listed"; }
grep -q "cell 1: resources.count=5, swarm.algorithm=cpfa" plan.txt || { cat plan.txt; fail "cell 1 not listed"; }
grep -q "0 runs already done in s.sqlite (new store), 6 to run" plan.txt || { cat plan.txt; fail "no runs count"; }
grep -q "nothing written" plan.txt || fail "no 'nothing written'"

# A finished sweep, then a partly stored one: the dry run counts the stored runs.
"$bin" sweep tiny.toml --db s.sqlite --quiet 2> run.log || { cat run.log; fail "sweep failed"; }
before=$(dump s.sqlite)
"$bin" sweep tiny.toml --db s.sqlite -n > plan2.txt || fail "dry run on a finished store failed"
grep -q "6 runs already done in s.sqlite (stored), 0 to run" plan2.txt || { cat plan2.txt; fail "finished count"; }
[ "$(dump s.sqlite)" = "$before" ] || fail "dry run changed the store"
/usr/bin/python3 - <<'PY'
import sqlite3
db = sqlite3.connect("s.sqlite")
db.execute("DELETE FROM runs WHERE run_index >= 3")
db.commit()
PY
"$bin" sweep tiny.toml --db s.sqlite --dry-run --jobs 2 > plan3.txt || fail "dry run on a partial store failed"
grep -q "3 runs already done in s.sqlite (stored), 3 to run" plan3.txt || { cat plan3.txt; fail "partial count"; }
grep -q "CPU time left about .* on 2 thread(s)" plan3.txt || { cat plan3.txt; fail "no CPU time estimate"; }
[ "$(query s.sqlite "SELECT COUNT(*) FROM runs")" = 3 ] || fail "dry run ran runs"

# A different sweep against the store: refused as the real sweep would be (exit 2, one line).
status=0
"$bin" sweep tiny.toml --db s.sqlite --dry-run --set run.max_time_s=50 > out.txt 2> err.txt || status=$?
[ "$status" = 2 ] || fail "different sweep: exit $status"
[ "$(wc -l < err.txt)" = 1 ] && grep -q -- "--force-new-sweep" err.txt || { cat err.txt; fail "refusal"; }
[ ! -s out.txt ] || fail "refused dry run printed a plan"
"$bin" sweep tiny.toml --db s.sqlite --dry-run --set run.max_time_s=50 --force-new-sweep > plan4.txt
grep -q "0 runs already done in s.sqlite (new sweep in this store), 6 to run" plan4.txt || { cat plan4.txt; fail "forced"; }
[ "$(query s.sqlite "SELECT COUNT(*) FROM sweeps")" = 1 ] || fail "dry run added a sweep"

# More replicates than stored: an extension, planned as one (the 3 stored runs kept).
"$bin" sweep tiny.toml --db s.sqlite --dry-run --replicates 6 > plan5.txt || fail "dry run of an extension failed"
grep -q "3 runs already done in s.sqlite (stored with 3 replicates, extended to 6), 9 to run" plan5.txt ||
  { cat plan5.txt; fail "extension plan"; }
[ "$(query s.sqlite "SELECT replicates FROM sweeps")" = 3 ] || fail "dry run extended the sweep"
# Fewer replicates than stored: refused, naming the stored count.
status=0
"$bin" sweep tiny.toml --db s.sqlite --dry-run --replicates 2 > out.txt 2> err.txt || status=$?
[ "$status" = 2 ] && grep -q "with 3 replicates, more than the 2 asked for" err.txt || { cat err.txt; fail "fewer replicates"; }

# Bad input is still bad input.
status=0
"$bin" sweep tiny.toml --db new.sqlite --dry-run --set swarm.robts=2 > out.txt 2> err.txt || status=$?
[ "$status" = 2 ] && [ "$(wc -l < err.txt)" = 1 ] && [ ! -e new.sqlite ] || { cat err.txt; fail "bad --set"; }
echo "PASS"
