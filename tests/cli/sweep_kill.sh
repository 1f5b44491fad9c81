#!/bin/bash
# kill -9 a sweep mid-way, resume it, and compare with an uninterrupted sweep: the stores
# must be identical apart from wall_s, and the killed store must pass integrity_check.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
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

dump() {  # every table ordered by key, without wall_s
  python3 - "$1" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
tables = [("meta", "key"), ("sweeps", "sweep_id"), ("runs", "run_id"),
          ("milestones", "run_id, kind, fraction"), ("pickups", "run_id, idx"),
          ("deliveries", "run_id, idx")]
for table, order in tables:
    cursor = db.execute(f"SELECT * FROM {table} ORDER BY {order}")
    names = [d[0] for d in cursor.description]
    keep = [i for i, n in enumerate(names) if n != "wall_s"]
    print(table, [names[i] for i in keep])
    for row in cursor:
        print(repr([row[i] for i in keep]))
PY
}
query() { python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute(sys.argv[2]).fetchone()[0])" "$1" "$2"; }

"$bin" sweep kill.toml --db reference.sqlite --jobs 2 --quiet 2> reference.log

# Progress lines (stderr is not a terminal) appear every 10 %; kill once 20 % are stored.
"$bin" sweep kill.toml --db killed.sqlite --jobs 2 2> killed.log &
pid=$!
for _ in $(seq 1 3000); do
  stored=$(grep -oE "[0-9]+/$total runs" killed.log 2>/dev/null | tail -1 | cut -d/ -f1 || true)
  [ "${stored:-0}" -ge $((total / 5)) ] && break
  sleep 0.02
done
kill -9 "$pid"
wait "$pid" 2>/dev/null && { echo "FAIL: the sweep was not killed"; exit 1; }

done_runs=$(query killed.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")
echo "killed after $done_runs of $total runs"
if [ "$done_runs" -lt 1 ] || [ "$done_runs" -ge "$total" ]; then
  echo "FAIL: expected the kill to land mid-way (done $done_runs of $total)"; exit 1
fi
[ "$(query killed.sqlite "PRAGMA integrity_check")" = ok ] || { echo "FAIL: integrity_check"; exit 1; }
# Every stored run is whole: 20 milestones and one pickups row per picked-up resource.
partial=$(query killed.sqlite "SELECT COUNT(*) FROM runs r WHERE
  (SELECT COUNT(*) FROM milestones m WHERE m.run_id = r.run_id) != 20 OR
  (SELECT COUNT(*) FROM pickups p WHERE p.run_id = r.run_id) != r.picked_up")
[ "$partial" = 0 ] || { echo "FAIL: $partial half-written runs"; exit 1; }

"$bin" sweep kill.toml --db killed.sqlite --jobs 2 --quiet 2> resumed.log
grep -q "($((total - done_runs)) now, 0 failed)" resumed.log ||
  { cat resumed.log; echo "FAIL: resume did not skip the $done_runs done runs"; exit 1; }
[ "$(query killed.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")" = "$total" ]

if ! diff <(dump reference.sqlite) <(dump killed.sqlite) > diff.txt; then
  head -20 diff.txt; echo "FAIL: resumed store differs from the uninterrupted one"; exit 1
fi
echo "PASS: killed at $done_runs/$total, resumed store identical to the uninterrupted one"
