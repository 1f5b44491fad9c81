#!/bin/bash
# `swarmforage evolve` from the command line: bad evolve files (exit 2, one line naming
# file:line or the key, nothing written), a toy run that improves and prints its best genome
# (stdout = --best-out, a valid experiment file), identical when repeated, refusal of another
# evolution in the same store, and the same store under mpirun -np 3.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$1
root=$2
toy=$root/experiments/evolve/toy.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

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
  [ ! -s out.txt ] || fail "$what: printed to stdout"
}
cp "$toy" toy.toml
line_of() { grep -n -- "$1" toy.toml | head -1 | cut -d: -f1; }
sed 's/^population = 8/population = 1/' toy.toml > pop.toml
sed 's/^max = 0.5/max = 1.5/' toy.toml > bound.toml
sed 's/^sigma = 0.05/sigam = 0.05/' toy.toml > typo.toml
sed 's/"cpfa.prob_return_to_nest"/"cpfa.squared_reached_quirk"/' toy.toml > bool.toml
sed 's/^selection = "tournament"/selection = "best"/' toy.toml > select.toml
sed 's/^robots = 6/robots = 6.5/' toy.toml > base.toml
expect_bad "population 1" "pop.toml:$(line_of '^population'): key 'evolve.population'" \
  evolve pop.toml --db bad.sqlite
expect_bad "max above range" "bound.toml:$(line_of '^max = 0.5'): gene 'cpfa.prob_return_to_nest' max" \
  evolve bound.toml --db bad.sqlite
expect_bad "gene typo" "typo.toml:$(line_of '^sigma = 0.05'): unknown key 'evolve.genes.sigam'" \
  evolve typo.toml --db bad.sqlite
expect_bad "boolean gene" "only real and integer keys" evolve bool.toml --db bad.sqlite
expect_bad "selection" "select.toml:$(line_of '^selection'): key 'evolve.selection'" \
  evolve select.toml --db bad.sqlite
expect_bad "base key" "base.toml:$(line_of '^robots'): key 'swarm.robots'" evolve base.toml --db bad.sqlite
expect_bad "--set" "swarm.robts" evolve toy.toml --db bad.sqlite --set swarm.robts=3
expect_bad "--trials 0" "--trials 0" evolve toy.toml --db bad.sqlite --trials 0
expect_bad "--best-out dir" "no directory" evolve toy.toml --db bad.sqlite --best-out nodir/best.toml
echo "just notes" > notes.txt
expect_bad "db not SQLite" "notes.txt: not an SQLite database" evolve toy.toml --db notes.txt

# A toy run: progress per generation, fitness improves, the best genome on stdout and in a file.
"$bin" evolve toy.toml --db a.sqlite --jobs 2 --best-out best.toml > best_stdout.toml 2> a.log ||
  { cat a.log; fail "evolve failed"; }
[ "$(grep -c "toy: generation [0-9]/4: best .*, mean .*, diversity" a.log)" = 5 ] ||
  { cat a.log; fail "expected 5 progress lines"; }
cmp best.toml best_stdout.toml || fail "--best-out differs from stdout"
grep -q "^\[cpfa\]$" best.toml && grep -q "^prob_return_to_nest = " best.toml || fail "fragment: $(cat best.toml)"
"$bin" run best.toml --quiet || fail "the best fragment is not a valid experiment file"
first=$(query a.sqlite "SELECT mean_fitness FROM generations WHERE generation = 0")
last=$(query a.sqlite "SELECT mean_fitness FROM generations WHERE generation = 4")
/usr/bin/python3 -c "import sys; sys.exit(0 if $last > $first else 1)" || fail "mean fitness $first -> $last"
echo "toy: mean fitness $first -> $last"

# Repeated: identical store and output; re-running the finished command runs nothing.
"$bin" evolve toy.toml --db b.sqlite --jobs 1 --quiet > b_stdout.toml
cmp best_stdout.toml b_stdout.toml || fail "repeated run printed another best genome"
same_store a.sqlite b.sqlite "repeated run" "${evolve_tables[@]}"
"$bin" evolve toy.toml --db a.sqlite > again.toml 2> again.log
grep -q "already done" again.log || { cat again.log; fail "finished evolution re-ran"; }
cmp best_stdout.toml again.toml || fail "resumed-finished run printed another best genome"

# Another evolution: refused (one line naming both hashes), then added with the flag.
hash=$(query a.sqlite "SELECT evolve_hash FROM evolutions")
status=0
"$bin" evolve toy.toml --db a.sqlite --seed 8 > /dev/null 2> other.log || status=$?
[ "$status" = 2 ] && [ "$(wc -l < other.log)" = 1 ] || { cat other.log; fail "other evolution: exit $status"; }
grep -q "$hash" other.log && grep -q -- "--force-new-evolution" other.log || fail "$(cat other.log)"
"$bin" evolve toy.toml --db a.sqlite --seed 8 --generations 2 --force-new-evolution --quiet > /dev/null
[ "$(query a.sqlite "SELECT COUNT(*) FROM generations WHERE evolution_id = 2")" = 2 ] || fail "forced"

# Under MPI: the same store and the same best genome.
if command -v mpirun > /dev/null; then
  mpirun --oversubscribe --allow-run-as-root -np 3 "$bin" evolve toy.toml --db m.sqlite \
    > m_stdout.toml 2> m.log || { cat m.log; fail "evolve under mpirun"; }
  grep -q "MPI worker rank" m.log || { cat m.log; fail "did not use the MPI ranks"; }
  cmp best_stdout.toml m_stdout.toml || fail "MPI best genome differs"
  same_store b.sqlite m.sqlite "MPI" "${evolve_tables[@]}"
else
  fail "mpirun not found (Debian: openmpi-bin)"
fi
echo "PASS: evolve CLI (errors, improvement, determinism, refusal, MPI)"
