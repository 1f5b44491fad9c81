#!/bin/bash
# kill -9 an evolution mid-way, re-run the same command, and compare with an uninterrupted
# run: the checkpoint stores must be identical apart from wall_s (and so must the best
# genome); a SIGINT stops cleanly with exit 130 and is resumed the same way.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# wait_generation LOG G: until generation G has been reported.
wait_generation() {
  for _ in $(seq 1 3000); do
    grep -q "generation $2/" "$1" 2> /dev/null && return 0
    sleep 0.02
  done
  fail "$1: generation $2 never finished"
}
args=(evolve "$root/experiments/evolve/toy.toml" --generations 10 --trials 3 --jobs 2)

"$bin" "${args[@]}" --db whole.sqlite > whole.toml 2> whole.log || { cat whole.log; fail "reference"; }

for signal in KILL INT; do
  db=$signal.sqlite
  "$bin" "${args[@]}" --db "$db" > /dev/null 2> "$signal.log" &
  pid=$!
  wait_generation "$signal.log" 2
  kill -"$signal" "$pid"
  status=0
  wait "$pid" || status=$?
  kept=$(query "$db" "SELECT COUNT(*) FROM generations")
  echo "SIG$signal: exit $status with $kept of 10 generations stored"
  [ "$kept" -ge 3 ] && [ "$kept" -lt 10 ] || fail "SIG$signal landed at generation $kept"
  [ "$(query "$db" "PRAGMA integrity_check")" = ok ] || fail "SIG$signal: integrity_check"
  [ "$(query "$db" "SELECT COUNT(*) FROM genomes")" = $((kept * 8)) ] || fail "half a generation"
  if [ "$signal" = INT ]; then
    [ "$status" = 130 ] || { cat "$signal.log"; fail "SIGINT: exit $status, expected 130"; }
    grep -q "run the same command to resume" "$signal.log" || fail "no resume hint"
  fi
  "$bin" "${args[@]}" --db "$db" > resumed.toml 2> resumed.log || { cat resumed.log; fail "resume"; }
  grep -q "generations $kept..9 of 10" resumed.log || { cat resumed.log; fail "did not continue at $kept"; }
  cmp whole.toml resumed.toml || fail "SIG$signal: resumed best genome differs"
  same_store whole.sqlite "$db" "SIG$signal" "${evolve_tables[@]:1}"  # the tables, not meta
done
echo "PASS: killed and interrupted evolutions resume to the uninterrupted store"
