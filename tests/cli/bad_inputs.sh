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
mkdir -p "$base/store"
cp -r "$corpus/exp" "$corpus/sweep" "$corpus/csv" "$corpus/evolve" "$base/"
make_stores() {
  cd "$base/store" || exit 1
  "$bin" sweep ../sweep/good.toml --db good.sqlite --quiet 2> /dev/null &&
    "$bin" sweep ../sweep/other.toml --db other.sqlite --quiet 2> /dev/null ||
    { echo "FAIL: cannot make the reference stores"; exit 1; }
  head -c 3000 good.sqlite > truncated.sqlite        # a store cut short (e.g. a failed copy)
  head -c 100 good.sqlite > header_only.sqlite       # just the SQLite header page start
  echo "notes, not a database" > notes.sqlite
  cp good.sqlite readonly.sqlite && chmod 444 readonly.sqlite
  cp good.sqlite v99.sqlite
  /usr/bin/python3 - <<'PY' || exit 1
import sqlite3
db = sqlite3.connect("v99.sqlite")
db.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
db.commit()
db.close()
db = sqlite3.connect("foreign.sqlite")  # some other program's database
db.execute("CREATE TABLE measurements (t REAL, value REAL)")
db.commit()
db.close()
PY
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
