#!/bin/bash
# Golden outputs: results pinned, so that a change that alters any result is seen.
#   tests/golden/golden.sh check  [BIN]   compare (ctest cli.golden; BIN default build/swarmforage)
#   tests/golden/golden.sh update [BIN]   rewrite runs.sha256 and sweep_store.txt from BIN
# runs.sha256: the SHA-256 of `swarmforage run --json --seed 20251 ARGS` for each line of
# runs.txt, without its "wall_s" line. sweep_store.txt: every table of the store of
# `swarmforage sweep sweep.toml` (without wall_s, the commented texts, meta.created_by and the
# meta build_* keys: these name the build, which golden results must not depend on; the
# builds and run_builds tables, which say the same per sweep and run, are not listed either).
# A change that alters results updates these files in the same commit and says why
# (tests/golden/README.md).
set -euo pipefail
mode=${1:-check}
here=$(cd "$(dirname "$0")" && pwd)
bin=$(realpath "${2:-$here/../../build/swarmforage}")
[ "$mode" = check ] || [ "$mode" = update ] || { echo "usage: $0 check|update [BIN]"; exit 2; }
[ -x "$bin" ] || { echo "FAIL: no swarmforage binary at $bin (build first)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# --- single runs ------------------------------------------------------------------------------
: > "$work/runs.sha256"
while IFS='|' read -r name args; do
  name=$(echo "$name" | xargs)
  [ -z "$name" ] || [[ $name == \#* ]] && continue
  read -r -a words <<< "$args"
  "$bin" run --json --seed 20251 "${words[@]}" > "$work/$name.json" ||
    { echo "FAIL: run $name failed"; exit 1; }
  grep -v '^  "wall_s": ' "$work/$name.json" > "$work/$name.canonical"
  grep -q '"wall_s"' "$work/$name.canonical" && { echo "FAIL: $name: wall_s left in"; exit 1; }
  echo "$(sha256sum < "$work/$name.canonical" | cut -d' ' -f1)  $name" >> "$work/runs.sha256"
done < "$here/runs.txt"

# --- a whole sweep store ------------------------------------------------------------------------
cp "$here/sweep.toml" "$work/sweep.toml"
(cd "$work" && "$bin" sweep sweep.toml --db golden.sqlite --jobs 2 --quiet 2> sweep.log) ||
  { cat "$work/sweep.log"; echo "FAIL: the golden sweep failed"; exit 1; }
/usr/bin/python3 - "$work/golden.sqlite" > "$work/sweep_store.txt" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
tables = [("meta", "key"), ("sweeps", "sweep_id"), ("runs", "run_id"),
          ("milestones", "run_id, kind, fraction"), ("pickups", "run_id, idx"),
          ("deliveries", "run_id, idx"), ("timeseries", "run_id, time_s"),
          ("claims", "sweep_id, run_index")]
print("# The store of `swarmforage sweep tests/golden/sweep.toml`, without wall_s,")
print("# sweeps.base_config, sweeps.file_text, the runs' configuration columns (config_hash")
print("# covers them) and meta.created_by.")
print("# Regenerate: tests/golden/golden.sh update (see README.md).")
for table, order in tables:
    cursor = db.execute(f"SELECT * FROM {table} ORDER BY {order}")
    names = [d[0] for d in cursor.description]
    # wall_s varies; base_config and file_text carry comments (documentation edits are not
    # result changes; the sweep hash covers the values).
    # The runs' configuration columns are left out too: config_hash covers them.
    keep = [i for i, n in enumerate(names) if n not in ("wall_s", "base_config", "file_text")
            and not (table == "runs" and "." in n)]
    print(f"== {table}", [names[i] for i in keep])
    for row in cursor:
        if table == "meta" and (row[0] == "created_by" or row[0].startswith("build_")):
            continue
        print(repr([row[i] for i in keep]))
PY

if [ "$mode" = update ]; then
  cp "$work/runs.sha256" "$here/runs.sha256"
  cp "$work/sweep_store.txt" "$here/sweep_store.txt"
  echo "updated tests/golden/runs.sha256 ($(wc -l < "$here/runs.sha256") runs) and" \
    "tests/golden/sweep_store.txt; commit them with the reason the results changed"
  exit 0
fi
status=0
if ! diff -u "$here/runs.sha256" "$work/runs.sha256" > "$work/runs.diff"; then
  echo "FAIL: these golden runs give other results now:"
  grep '^+[0-9a-f]' "$work/runs.diff" | awk '{print "  " $2}'
  grep '^-[0-9a-f]' "$work/runs.diff" | awk '{print $2}' | sort > "$work/old"
  grep '^+[0-9a-f]' "$work/runs.diff" | awk '{print $2}' | sort > "$work/new"
  comm -23 "$work/old" "$work/new" | sed 's/^/  (no longer run) /'
  status=1
fi
if ! diff -u "$here/sweep_store.txt" "$work/sweep_store.txt" > "$work/store.diff"; then
  echo "FAIL: the golden sweep store differs (first lines of the diff):"
  head -30 "$work/store.diff" | cut -c1-240 | sed 's/^/  /'
  status=1
fi
if [ "$status" != 0 ]; then
  echo "If the change of results is intended (physics, a controller), run"
  echo "  tests/golden/golden.sh update $bin"
  echo "and commit runs.sha256 and sweep_store.txt with the change, saying why (README.md)."
  exit 1
fi
echo "PASS: $(wc -l < "$here/runs.sha256") golden runs and the golden sweep store unchanged"
