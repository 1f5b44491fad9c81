#!/bin/bash
# kill -9 a sweep mid-way, resume it, and compare with an uninterrupted sweep: the stores
# must be identical apart from wall_s, and the killed store must pass integrity_check.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# About 50 ms of CPU per run: long enough to kill mid-way, short enough for CI.
cat > kill.toml <<'TOML'
[swarm]
robots = 16
[arena]
size_m = 14
[resources]
count = 32
[run]
max_time_s = 8000
[sweep]
name = "kill"
seed = 99
replicates = 16
[sweep.axes]
"resources.distribution" = ["clustered", "powerlaw", "random"]
"swarm.algorithm" = ["cpfa"]
TOML
total=48


"$bin" sweep kill.toml --db reference.sqlite --jobs 2 --quiet 2> reference.log

# Progress lines (stderr is not a terminal) appear every 10 %; kill once 20 % are stored.
"$bin" sweep kill.toml --db killed.sqlite --jobs 2 2> killed.log &
pid=$!
wait_stored killed.log "$total" $((total / 5))
kill -9 "$pid"
wait "$pid" 2>/dev/null && { echo "FAIL: the sweep was not killed"; exit 1; }

done_runs=$(query killed.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")
echo "killed after $done_runs of $total runs"
if [ "$done_runs" -lt 1 ] || [ "$done_runs" -ge "$total" ]; then
  echo "FAIL: expected the kill to land mid-way (done $done_runs of $total)"; exit 1
fi
whole_runs killed.sqlite

"$bin" sweep kill.toml --db killed.sqlite --jobs 2 --quiet 2> resumed.log
grep -q "($((total - done_runs)) now, 0 failed)" resumed.log ||
  { cat resumed.log; echo "FAIL: resume did not skip the $done_runs done runs"; exit 1; }
[ "$(query killed.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")" = "$total" ]

same_store reference.sqlite killed.sqlite "resumed vs uninterrupted"
echo "PASS: killed at $done_runs/$total, resumed store identical to the uninterrupted one"
