#!/bin/bash
# `swarmforage sweep` and `export` from the command line: bad input (exit 2, one line, no
# file written), resume, refusal of a different sweep, --force-new-sweep, CSV export.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

write_tiny_sweep tiny.toml

# expect_bad WHAT PATTERN ARGS...: exit 2, a single stderr line matching PATTERN, no store.
expect_bad() {
  local what=$1 pattern=$2
  shift 2
  local status=0
  "$bin" "$@" > out.txt 2> err.txt || status=$?
  [ "$status" = 2 ] || { cat err.txt; fail "$what: exit $status, expected 2"; }
  [ "$(wc -l < err.txt)" = 1 ] || { cat err.txt; fail "$what: expected one line on stderr"; }
  grep -q -- "$pattern" err.txt || { cat err.txt; fail "$what: message lacks '$pattern'"; }
  [ ! -e bad.sqlite ] || fail "$what: created bad.sqlite"
}

sed 's/replicates = 3/replicates = 0/' tiny.toml > zero.toml
sed 's/"resources.count" = \[3, 5\]/"resources.count" = []/' tiny.toml > empty.toml
sed 's/robots = 4/robot = 4/' tiny.toml > unknown.toml
sed 's/\[3, 5\]/[3, "five"]/' tiny.toml > type.toml
expect_bad "missing file" "missing.toml" sweep missing.toml --db bad.sqlite
expect_bad "replicates 0" "zero.toml:10: key 'sweep.replicates'" sweep zero.toml --db bad.sqlite
expect_bad "empty axis" "empty.toml:12: axis 'resources.count': empty" sweep empty.toml --db bad.sqlite
expect_bad "unknown key" "unknown.toml:2: unknown key 'swarm.robot'" sweep unknown.toml --db bad.sqlite
expect_bad "wrong type" "type.toml:12: key 'resources.count'" sweep type.toml --db bad.sqlite
expect_bad "--replicates 0" "replicates" sweep tiny.toml --db bad.sqlite --replicates 0
expect_bad "--set unknown" "swarm.robts" sweep tiny.toml --db bad.sqlite --set swarm.robts=2
expect_bad "--set run.seed" "run.seed" sweep tiny.toml --db bad.sqlite --set run.seed=2
echo "just notes" > notes.txt
expect_bad "db not SQLite" "notes.txt: not an SQLite database" sweep tiny.toml --db notes.txt
[ "$(cat notes.txt)" = "just notes" ] || fail "notes.txt was modified"

# A sweep, then a resume that has nothing to do.
"$bin" sweep tiny.toml --db s.sqlite --jobs 2 2> run1.log || { cat run1.log; fail "sweep failed"; }
grep -q "tiny: 6/6 runs done" run1.log || { cat run1.log; fail "no summary line"; }
[ "$(query s.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")" = 6 ] || fail "6 runs expected"
[ "$(query s.sqlite "PRAGMA journal_mode")" = wal ] || fail "not WAL"
"$bin" sweep tiny.toml --db s.sqlite 2> run2.log
grep -q "all 6 runs already done" run2.log || { cat run2.log; fail "resume re-ran runs"; }

# A different sweep against the same store: refused, then added with --force-new-sweep.
hash=$(query s.sqlite "SELECT sweep_hash FROM sweeps")
status=0
"$bin" sweep tiny.toml --db s.sqlite --set run.max_time_s=50 2> mismatch.log || status=$?
[ "$status" = 2 ] || fail "mismatch: exit $status"
[ "$(wc -l < mismatch.log)" = 1 ] || fail "mismatch: expected one line"
for part in "s.sqlite" "'tiny'" "$hash" "--force-new-sweep"; do
  grep -q -- "$part" mismatch.log || { cat mismatch.log; fail "mismatch message lacks $part"; }
done
[ "$(query s.sqlite "SELECT COUNT(*) FROM sweeps")" = 1 ] || fail "refused sweep was stored"
"$bin" sweep tiny.toml --db s.sqlite --set run.max_time_s=50 --force-new-sweep --quiet 2> forced.log
[ "$(query s.sqlite "SELECT COUNT(*) FROM sweeps")" = 2 ] || fail "forced sweep not added"
[ "$(query s.sqlite "SELECT COUNT(*) FROM runs WHERE sweep_id = 2")" = 6 ] || fail "forced runs"

# Export: one CSV per table; bad stores exit 2 and write nothing.
"$bin" export s.sqlite --csv csv > export.log
for table in sweeps runs milestones pickups deliveries; do
  [ -s "csv/$table.csv" ] || fail "csv/$table.csv missing"
done
/usr/bin/python3 - <<'PY' || fail "CSV does not read back"
import csv
with open("csv/runs.csv", newline="") as f:
    rows = list(csv.DictReader(f))
assert len(rows) == 12, len(rows)
assert {r["swarm.algorithm"] for r in rows} == {"cpfa"}
with open("csv/sweeps.csv", newline="") as f:
    sweeps = list(csv.DictReader(f))
assert sweeps[0]["file_text"] == open("tiny.toml").read()
PY
# The store is `--db STORE` for export (and report) too, as for sweep; not both spellings.
"$bin" export --db s.sqlite --csv csv2 > export2.log
cmp csv/runs.csv csv2/runs.csv || fail "export --db differs from export STORE"
expect_bad "export store twice" "--db" export s.sqlite --db s.sqlite --csv bad.sqlite
"$bin" report --help | grep -q -- "--db" || fail "report --help lacks --db"
expect_bad "export missing" "missing.sqlite" export missing.sqlite --csv bad.sqlite
expect_bad "export text" "notes.txt: not an SQLite database" export notes.txt --csv bad.sqlite

# The paper sweeps parse, validate and run (one replicate of one simulated second per cell).
for experiment in exp1 exp2 exp3 ../arpc_variants; do
  "$bin" sweep "$root/experiments/paper/$experiment.toml" --db "paper-$(basename $experiment).sqlite" \
    --replicates 1 --set run.max_time_s=1 --quiet 2> paper.log || { cat paper.log; fail "$experiment.toml does not run"; }
  grep -q "runs done" paper.log || { cat paper.log; fail "$experiment.toml: no summary"; }
done
echo "PASS"
