# Helpers shared by the CLI tests (not *.sh, so ctest does not take it for a test), sourced
# before a test changes directory:
#   source "$(cd "$(dirname "$0")" && pwd)/common.bash"
# Stores are read with Debian's Python and its standard-library sqlite3.

fail() { echo "FAIL: $*"; exit 1; }

# write_tiny_sweep FILE: a sweep of 2 cells x 3 replicates of 4 robots for 100 s ("tiny").
write_tiny_sweep() {
  cat > "$1" <<'TOML'
[swarm]
robots = 4
[arena]
size_m = 4
[run]
max_time_s = 100
[sweep]
name = "tiny"
seed = 3
replicates = 3
[sweep.axes]
"resources.count" = [3, 5]
"swarm.algorithm" = ["cpfa"]
TOML
}

# query DB SQL: the first column of the first row.
query() {
  /usr/bin/python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute(sys.argv[2]).fetchone()[0])" "$1" "$2"
}

# The tables of a sweep store and of an evolve checkpoint store, as TABLE:ORDER.
sweep_tables=("meta:key" "sweeps:sweep_id" "runs:run_id" "milestones:run_id, kind, fraction"
              "pickups:run_id, idx" "deliveries:run_id, idx")
evolve_tables=("meta:key" "evolutions:evolution_id" "generations:evolution_id, generation"
               "genomes:evolution_id, generation, idx"
               "trials:evolution_id, generation, idx, trial")

# dump DB TABLE:ORDER...: each table's column names and rows in key order, without wall_s
# (the one column that differs between equal runs). Defaults to the sweep tables.
dump() {
  local db=$1
  shift
  [ $# -gt 0 ] || set -- "${sweep_tables[@]}"
  /usr/bin/python3 - "$db" "$@" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
for spec in sys.argv[2:]:
    table, order = spec.split(":", 1)
    cursor = db.execute(f"SELECT * FROM {table} ORDER BY {order}")
    names = [d[0] for d in cursor.description]
    keep = [i for i, n in enumerate(names) if n != "wall_s"]
    print(table, [names[i] for i in keep])
    for row in cursor:
        print(repr([row[i] for i in keep]))
PY
}

# same_store A B WHAT [TABLE:ORDER...]: the two stores are identical apart from wall_s.
same_store() {
  local a=$1 b=$2 what=$3
  shift 3
  diff <(dump "$a" "$@") <(dump "$b" "$@") > diff.txt || { head -20 diff.txt; fail "$what: stores differ"; }
}

# whole_runs DB: integrity_check passes and every stored run is whole (its 20 milestones, one
# pickups row per picked-up resource).
whole_runs() {
  [ "$(query "$1" "PRAGMA integrity_check")" = ok ] || fail "$1: integrity_check"
  local partial
  partial=$(query "$1" "SELECT COUNT(*) FROM runs r WHERE
    (SELECT COUNT(*) FROM milestones m WHERE m.run_id = r.run_id) != 20 OR
    (SELECT COUNT(*) FROM pickups p WHERE p.run_id = r.run_id) != r.picked_up")
  [ "$partial" = 0 ] || fail "$1: $partial half-written runs"
}

# wait_stored LOG TOTAL N: until the sweep's progress lines (every 10 % when stderr is not a
# terminal) report at least N of TOTAL runs stored.
wait_stored() {
  local stored
  for _ in $(seq 1 3000); do
    stored=$(grep -oE "[0-9]+/$2 runs" "$1" 2> /dev/null | tail -1 | cut -d/ -f1 || true)
    [ "${stored:-0}" -ge "$3" ] && return 0
    sleep 0.02
  done
  fail "$1: never reached $3 stored runs"
}

# need_browser ROOT: node and Debian's /usr/bin/chromium, and playwright-core in ROOT's
# node_modules (installed with npm ci when missing); the browser tests' setup.
need_browser() {
  command -v node >/dev/null || fail "node is required (Debian package nodejs)"
  [ -x /usr/bin/chromium ] || fail "/usr/bin/chromium is required (Debian package chromium)"
  if [ ! -f "$1/node_modules/playwright-core/package.json" ]; then
    echo "installing playwright-core (npm ci) into $1/node_modules"
    (cd "$1" && npm ci --no-audit --no-fund --loglevel=error) || fail "npm ci failed"
  fi
}
