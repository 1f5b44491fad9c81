#!/usr/bin/env bash
# `swarmforage import-argos`: each hand-written ARGoS file of tests/data/argos/ imports (exit
# 0), lists on stderr exactly the attributes of its NAME.unmapped file, and the TOML it prints
# runs as is (`run --seed 1 --set run.max_time_s=60`) with the imported values in force.
# Bad input is in the bad-input corpus (tests/bad_inputs/cases.txt, argos-*).
# Usage: import_argos.sh SWARMFORAGE_BINARY REPO_ROOT
set -euo pipefail
bin=$(realpath "$1")
data=$(realpath "$2")/tests/data/argos
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$data"

count=0
for file in *.argos; do
  name=${file%.argos}
  "$bin" import-argos "$file" > "$work/$name.toml" 2> "$work/$name.err" ||
    fail "import-argos $file exited $?: $(head -3 "$work/$name.err")"
  diff -u "$name.unmapped" "$work/$name.err" > "$work/diff" ||
    fail "import-argos $file: the not-mapped list differs from $name.unmapped: $(cat "$work/diff")"
  head -3 "$work/$name.toml" | grep -qF "$file" || fail "$name.toml: the header does not name $file"
  "$bin" run "$work/$name.toml" --seed 1 --set run.max_time_s=60 --json > "$work/$name.json" ||
    fail "run $name.toml (imported from $file) exited $?"
  count=$((count + 1))
done
[ "$count" -ge 5 ] || fail "only $count ARGoS files in tests/data/argos"

# The imported values are the ones the run uses.
/usr/bin/python3 - "$work" <<'PY' || fail "an imported value is not in force"
import json, sys
work = sys.argv[1]
def config(name):
    with open(f"{work}/{name}.json") as f:
        return json.load(f)["config"]
expect = {
    "cpfa_random": {"swarm.robots": 6, "swarm.placement": "nest", "arena.size_m": 10.0,
                    "resources.count": 64, "motion.forward_speed_mps": 0.16,
                    "cpfa.uninformed_search_variation_deg": 10.0, "run.max_time_s": 60.0},
    "cpfa_clustered": {"resources.distribution": "clustered", "resources.count": 48,
                       "resources.cluster_side": 4, "run.ticks_per_second": 32},
    "cpfa_powerlaw": {"resources.distribution": "powerlaw", "resources.count": 128},
    "arpc_authors": {"swarm.algorithm": "arpc", "arpc.variant": "authors-code",
                     "swarm.placement": "paper-grid", "arpc.lambda": 75,
                     "run.end_condition": "last-pickup"},
    "cpfa_unknown": {"swarm.placement": "random", "swarm.robots": 8},
}
bad = []
for name, keys in expect.items():
    c = config(name)
    flat = {f"{s}.{k}": v for s, t in c.items() if isinstance(t, dict) for k, v in t.items()}
    flat.update({k: v for k, v in c.items() if not isinstance(v, dict)})
    for key, value in keys.items():
        if flat.get(key) != value:
            bad.append(f"{name}: {key} = {flat.get(key)!r}, expected {value!r}")
if bad:
    print("\n".join(bad))
    sys.exit(1)
PY

# Importing is deterministic: the same file gives the same bytes.
"$bin" import-argos arpc_authors.argos 2> /dev/null | cmp -s - "$work/arpc_authors.toml" ||
  fail "two imports of arpc_authors.argos differ"
echo "PASS: $count ARGoS files imported, their unmapped lists exact, each TOML runs"
