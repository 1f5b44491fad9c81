#!/bin/bash
# Ctrl-C (SIGINT) stops a sweep gracefully: it starts no new run, commits the runs in
# flight, exits 130; the same command resumes it to a store identical to an uninterrupted one.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

cat > stop.toml <<'TOML'
[swarm]
robots = 16
[arena]
size_m = 14
[resources]
count = 32
[run]
max_time_s = 8000
[sweep]
seed = 7
replicates = 12
[sweep.axes]
"resources.distribution" = ["clustered", "powerlaw", "random"]
TOML
total=36


"$bin" sweep stop.toml --db reference.sqlite --jobs 1 --quiet 2> reference.log

"$bin" sweep stop.toml --db stopped.sqlite --jobs 2 2> stopped.log &
pid=$!
wait_stored stopped.log "$total" $((total / 5))
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" = 130 ] || { cat stopped.log; echo "FAIL: exit status $status after SIGINT, expected 130"; exit 1; }
grep -q "interrupted; .* run the same command to resume" stopped.log ||
  { cat stopped.log; echo "FAIL: no interruption summary"; exit 1; }

done_runs=$(query stopped.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")
echo "stopped after $done_runs of $total runs"
[ "$done_runs" -ge 1 ] && [ "$done_runs" -lt "$total" ] ||
  { echo "FAIL: expected the stop to land mid-way"; exit 1; }
[ "$(query stopped.sqlite "SELECT COUNT(*) FROM runs")" = "$done_runs" ]

"$bin" sweep stop.toml --db stopped.sqlite --quiet 2> resumed.log
grep -q "$total/$total runs done ($((total - done_runs)) now" resumed.log ||
  { cat resumed.log; echo "FAIL: resume did not run exactly the missing runs"; exit 1; }
# --jobs 1 reference vs. --jobs 2 + resume: identical apart from wall_s.
same_store reference.sqlite stopped.sqlite "resumed vs uninterrupted"
echo "PASS: SIGINT at $done_runs/$total, exit 130, resumed store identical"
