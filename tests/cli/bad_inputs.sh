#!/bin/bash
# The bad-input corpus (tests/bad_inputs/cases.txt): every case must exit 2 with exactly one
# line on stderr containing its fragment, print nothing on stdout, show no stack trace or
# sanitizer report, and leave its working directory exactly as it was (no store, CSV, HTML or
# PNG created, no file touched). Policy: docs/robustness.md.
# $1 = swarmforage binary, $2 = repository root. BAD_INPUTS_FILTER=regex runs matching cases.
set -uo pipefail
bin=$(realpath "$1")
corpus=$(realpath "$2")/tests/bad_inputs
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT

# --- the shared inputs: the corpus files plus generated result stores ----------------------
base=$work/base
mkdir -p "$base/store" "$base/special"
cp -r "$corpus/exp" "$corpus/sweep" "$corpus/csv" "$corpus/evolve" "$corpus/argos" "$corpus/layout" \
  "$base/"
make_stores() {
  cd "$base/store" || exit 1
  "$bin" sweep ../sweep/good.toml --db good.sqlite --quiet 2> /dev/null &&
    "$bin" sweep ../sweep/other.toml --db other.sqlite --quiet 2> /dev/null &&
    "$bin" evolve ../evolve/good.toml --db evolve.sqlite --generations 2 --quiet > /dev/null \
      2> /dev/null || { echo "FAIL: cannot make the reference stores"; exit 1; }
  ln -s nowhere/x.sqlite dangling.sqlite             # a link into a missing directory
  mkdir csvdir && cp good.sqlite csvdir/runs.csv     # a store named like an export file
  head -c 3000 good.sqlite > truncated.sqlite        # a store cut short (e.g. a failed copy)
  head -c 100 good.sqlite > header_only.sqlite       # just the SQLite header page start
  echo "notes, not a database" > notes.sqlite
  cp good.sqlite readonly.sqlite && chmod 444 readonly.sqlite
  cp good.sqlite v99.sqlite
  /usr/bin/python3 - <<'PY' || exit 1
import shutil, sqlite3
db = sqlite3.connect("v99.sqlite")
db.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
db.commit()
db.close()
db = sqlite3.connect("foreign.sqlite")  # some other program's database
db.execute("CREATE TABLE measurements (t REAL, value REAL)")
db.commit()
db.close()
db = sqlite3.connect("meta_only.sqlite")  # another program's database with a meta table
db.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
db.commit()
db.close()

def damaged(source, name, *statements):
    shutil.copy(source, name)
    db = sqlite3.connect(name)
    for statement in statements:
        db.execute(statement)
    db.commit()
    db.close()

last = "(SELECT MAX(generation) FROM generations)"
evolve_damage = {  # checkpoints of evolve/good.toml (generations 0 and 1) damaged by hand
    "evolve_missing_genome": [f"DELETE FROM genomes WHERE generation = {last} AND idx = 3"],
    "evolve_extra_genome": [f"INSERT INTO genomes SELECT evolution_id, generation, 8, fitness, "
                            f"genes FROM genomes WHERE generation = {last} AND idx = 0"],
    "evolve_short_genome": [f"UPDATE genomes SET genes = '[0.1]' WHERE generation = {last} "
                            "AND idx = 2"],
    "evolve_bad_genes": [f"UPDATE genomes SET genes = '[0.1, oops]' WHERE generation = {last} "
                         "AND idx = 2"],
    "evolve_gene_outside": [f"UPDATE genomes SET genes = '[1e308, 0.5]' WHERE generation = "
                            f"{last} AND idx = 1"],
    "evolve_bad_fitness": [f"UPDATE genomes SET fitness = 'lots' WHERE generation = {last} "
                           "AND idx = 1"],
    "evolve_gap": ["UPDATE generations SET generation = 5 WHERE generation = 1",
                   "UPDATE genomes SET generation = 5 WHERE generation = 1"],
    "evolve_bad_rng": [f"UPDATE generations SET rng_state = 'not-hex' WHERE generation = {last}"],
    "evolve_short_rng": [f"UPDATE generations SET rng_state = 'abc' WHERE generation = {last}"],
    "evolve_bad_seeds": [f"UPDATE generations SET trial_seeds = '[1, 2]' WHERE generation = "
                         f"{last}"],
    "evolve_best_index": [f"UPDATE generations SET best_index = 99 WHERE generation = {last}"],
}
for name, statements in evolve_damage.items():
    damaged("evolve.sqlite", name + ".sqlite", *statements)
sweep_damage = {  # stores of sweep/good.toml (4 runs) damaged by hand
    "sweep_twice": ["INSERT INTO sweeps SELECT NULL, name, file_path, file_text, sweep_hash, "
                    "base_config, axes, replicates, seed, total_runs, 100 FROM sweeps"],
    "sweep_total": ["UPDATE sweeps SET total_runs = 99"],
    "sweep_total_text": ["UPDATE sweeps SET total_runs = 'four'"],
    "sweep_first_id": ["UPDATE sweeps SET first_run_id = -5"],
    "sweep_run_index": ["UPDATE runs SET run_index = 40 WHERE run_id = 2"],
    "sweep_status": ["UPDATE runs SET status = 'maybe' WHERE run_id = 2"],
    "sweep_seed": ["UPDATE runs SET seed = 5 WHERE run_id = 2"],
    "sweep_cell": ["UPDATE runs SET cell_index = 1 WHERE run_id = 2"],
    "sweep_stray": ["UPDATE runs SET sweep_id = 7 WHERE run_id = 3"],
}
for name, statements in sweep_damage.items():
    damaged("good.sqlite", name + ".sqlite", *statements)
report_damage = {  # stores the report cannot use
    "report_bad_time": ["UPDATE runs SET sim_time_s = 'abc' WHERE run_id = 1"],
    "report_bad_fraction": ["UPDATE milestones SET fraction = 'half' WHERE run_id = 1 AND "
                            "kind = 'pickup' AND fraction = 0.5"],
    "report_bad_replicates": ["UPDATE sweeps SET replicates = 'two'"],
    "report_bad_algorithm": ["UPDATE runs SET \"swarm.algorithm\" = NULL WHERE run_id = 3"],
}
for name, statements in report_damage.items():
    damaged("good.sqlite", name + ".sqlite", *statements)
PY
  cd "$base/special" || exit 1
  mkfifo fifo.toml                                   # a FIFO: nothing ever written to it
  truncate -s 2M huge.toml                           # over the 1 MiB input limit (sparse)
  ln -s ../exp/good.toml good_link.toml              # another name of an input file
  ln ../exp/good.toml good_hard.toml                 # a hard link: the same file again
  echo "time_s" > readonly.csv && chmod 444 readonly.csv
  mkdir readonly_dir && cp ../store/good.sqlite readonly_dir/store.sqlite && chmod 555 readonly_dir
  cd - > /dev/null || exit 1
}
make_stores

# Root ignores file modes; "unprivileged" cases drop that override (when not root, chmod
# already works).
unprivileged=()
[ "$(id -u)" = 0 ] &&
  unprivileged=(setpriv --bounding-set=-dac_override,-dac_read_search,-fowner --inh-caps=-all)
has_option() {  # has_option CMD[:FLAG]: the command (and flag) exist in this binary
  local command=${1%%:*} flag=${1#*:}
  [ "$flag" = "$1" ] && flag=""
  local help
  help=$("$bin" "$command" --help 2>/dev/null) || return 1
  [ -z "$flag" ] || grep -q -- "$flag" <<< "$help"
}
# Every file with its size, mode and mtime, every directory by name (SQLite creating and
# deleting a side file changes a directory's mtime, not its contents).
listing() { find . \( -type f -printf '%p %s %m %T@\n' \) -o \( ! -type f -printf '%p/\n' \) | sort; }
trim() {  # trim VAR: strips leading and trailing blanks (builtins only: forks are slow here)
  local s=${!1}
  s=${s#"${s%%[![:space:]]*}"}
  printf -v "$1" '%s' "${s%"${s##*[![:space:]]}"}"
}

# Cases run one after the other in one copy of base/; since a passing case changes nothing,
# the copy is only renewed after a failure.
dir=$work/case
fresh_copy() {
  [ ! -e "$dir" ] || chmod -R u+w "$dir"
  rm -rf "$dir" && cp -a "$base" "$dir" && chmod 777 "$dir" || exit 1
  cd "$dir" || exit 1
  before=$(listing)
}
fresh_copy

tried=0 passed=0 skipped=0
failures=()
check_case() {  # name args fragment options
  local name=$1 args=$2 fragment=$3 options=$4
  local out=$work/stdout err=$work/stderr problems=() status=0 text=""
  local -a words=() runner=()
  eval "words=($args)"
  [[ $options == *unprivileged* ]] && runner=("${unprivileged[@]}")
  timeout 120 "${runner[@]}" "$bin" "${words[@]}" > "$out" 2> "$err" || status=$?
  IFS= read -r -d '' text < "$err"
  local newlines=${text//[!$'\n']/}
  [ "$status" = 2 ] || problems+=("exit status $status, expected 2")
  [[ ${#newlines} = 1 && $text == *$'\n' ]] ||
    problems+=("expected exactly one line on stderr, got ${#newlines}")
  [[ $text == *"$fragment"* ]] || problems+=("stderr lacks: $fragment")
  if [[ $options =~ maxline=([0-9]+) ]] && [ "${#text}" -gt "${BASH_REMATCH[1]}" ]; then
    problems+=("the line has ${#text} characters, more than ${BASH_REMATCH[1]}")
  fi
  [ ! -s "$out" ] || problems+=("wrote to stdout")
  local crash='terminate called|Sanitizer|runtime error:|Segmentation|Aborted|what\(\)|Traceback|#[0-9]+ 0x'
  [[ $text =~ $crash ]] && problems+=("crash, stack trace or sanitizer report")
  local after
  after=$(listing)
  [ "$after" = "$before" ] ||
    problems+=("changed the directory: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -3 | tr '\n' ' ')")
  if [ ${#problems[@]} = 0 ]; then
    passed=$((passed + 1))
  else
    failures+=("$name")
    echo "FAIL $name: swarmforage $args"
    printf '  - %s\n' "${problems[@]}"
    printf '%s' "$text" | head -5 | sed 's/^/  stderr: /'
    fresh_copy
  fi
}

while IFS= read -r line; do
  [[ -z ${line//[[:space:]]/} || $line == \#* ]] && continue
  IFS='|' read -r name args fragment options <<< "$line"
  options=${options:-}
  trim name && trim args && trim fragment && trim options
  [ -n "${BAD_INPUTS_FILTER:-}" ] && ! [[ $name =~ $BAD_INPUTS_FILTER ]] && continue
  if [[ $options =~ needs=([^[:space:]]+) ]] && ! has_option "${BASH_REMATCH[1]}"; then
    skipped=$((skipped + 1))
    continue
  fi
  tried=$((tried + 1))
  check_case "$name" "$args" "$fragment" "$options"
done < "$corpus/cases.txt"

echo "bad inputs: $passed/$tried passed, $skipped skipped (command not in this build)"
if [ ${#failures[@]} -gt 0 ]; then
  echo "FAIL: ${failures[*]}"
  exit 1
fi
[ "$tried" -ge 40 ] || { echo "FAIL: only $tried cases ran (expected at least 40)"; exit 1; }
echo "PASS"
