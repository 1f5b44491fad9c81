#!/bin/bash
# Ctrl-C, kill and kill -9 during `swarmforage report`: the signal reaches the Python child,
# the command waits for it and ends with one line and 128 + the signal; no Python process is
# left running; the output folder is exactly the previous report (never part of a new one)
# and no temporary folder is left behind.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# A store whose report takes a few seconds (Experiment I: a box plot per distribution).
cat > many.toml <<'TOML'
[swarm]
robots = 4
[arena]
size_m = 6
[run]
max_time_s = 200
[sweep]
name = "many"
replicates = 4
[sweep.axes]
"resources.distribution" = ["random", "clustered", "powerlaw"]
"resources.count" = [4, 8, 12]
"swarm.algorithm" = ["cpfa", "gpfa", "arpc", "ddsa"]
TOML
"$bin" sweep many.toml --db many.sqlite --quiet 2> /dev/null
"$bin" report many.sqlite --out rep > /dev/null || fail "first report"
cp -a rep previous

# child_of PID: the Python child of the report command, once it runs.
child_of() {
  for _ in $(seq 1 500); do
    local child
    child=$(pgrep -P "$1" || true)
    [ -n "$child" ] && { echo "$child"; return 0; }
    sleep 0.01
  done
  return 1
}
# staging_started: the report has begun writing into its temporary folder.
staging_started() {
  for _ in $(seq 1 1000); do
    find . -maxdepth 2 -path './.rep.report-*/*' | grep -q . && return 0
    sleep 0.01
  done
  return 1
}

for attempt in "INT early" "TERM early" "INT writing" "TERM writing" "HUP writing" "KILL writing"; do
  read -r signal when <<< "$attempt"
  "$bin" report many.sqlite --out rep > out.txt 2> err.txt &
  pid=$!
  child=$(child_of "$pid") || fail "$attempt: no Python child"
  if [ "$when" = writing ]; then
    staging_started || fail "$attempt: the report never started writing"
  fi
  kill -"$signal" "$pid"
  status=0
  wait "$pid" 2> /dev/null || status=$?
  for _ in $(seq 1 300); do kill -0 "$child" 2> /dev/null || break; sleep 0.01; done
  kill -0 "$child" 2> /dev/null && fail "$attempt: the Python child is still running"
  if [ "$signal" = KILL ]; then
    [ "$status" = 137 ] || fail "$attempt: exit $status"
    for _ in $(seq 1 300); do ls -a | grep -q '\.rep\.report-' || break; sleep 0.01; done
  else
    case $signal in INT) expected=130 ;; TERM) expected=143 ;; HUP) expected=129 ;; esac
    # The report may have completed just before the signal: then it exits 0 with a whole report.
    if [ "$status" = 0 ]; then
      echo "note: $attempt: the report had finished"
      cp -a rep previous
      continue
    fi
    [ "$status" = "$expected" ] || { cat err.txt; fail "$attempt: exit $status, expected $expected"; }
    [ "$(grep -c . err.txt)" = 1 ] || { cat err.txt; fail "$attempt: expected one line on stderr"; }
    grep -qE 'Traceback|Error' err.txt && { cat err.txt; fail "$attempt: a traceback"; }
    grep -q "interrupted by SIG$signal" err.txt || { cat err.txt; fail "$attempt: unclear message"; }
  fi
  ls -a | grep -q '\.rep\.report-' && fail "$attempt: a temporary folder was left behind"
  diff -r previous rep > /dev/null || fail "$attempt: the report folder changed"
  echo "ok: $attempt: exit $status, $(head -c 120 err.txt)"
done
echo "PASS: interrupted reports leave the previous report whole and no process behind"
