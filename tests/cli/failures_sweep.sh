#!/bin/bash
# Robot failures in a sweep (docs/failures.md): an axis over failures.rate_per_hour stores the
# failure telemetry in the runs' extras (robots_failed, resources_dropped, resources_lost, only
# where failures are on) and `swarmforage report` draws completion against that axis.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

cat > failrate.toml <<'TOML'
[swarm]
robots = 6
placement = "nest"
[arena]
size_m = 4
[resources]
count = 12
[run]
max_time_s = 600
[sweep]
name = "failrate"
seed = 3
replicates = 3
[sweep.axes]
"failures.rate_per_hour" = [0, 2, 8]
"swarm.algorithm" = ["cpfa"]
TOML
"$bin" sweep failrate.toml --db f.sqlite --quiet 2> /dev/null || fail "the sweep failed"

# Every run with failures on carries the telemetry; runs with rate 0 do not (off = unchanged).
with=$(query f.sqlite "SELECT count(*) FROM runs WHERE \"failures.rate_per_hour\" > 0
                       AND json_extract(extras, '$.robots_failed') IS NOT NULL
                       AND json_extract(extras, '$.resources_lost') IS NOT NULL")
[ "$with" = 6 ] || fail "runs with failures storing robots_failed/resources_lost: $with, expected 6"
without=$(query f.sqlite "SELECT count(*) FROM runs WHERE \"failures.rate_per_hour\" = 0
                          AND json_extract(extras, '$.robots_failed') IS NULL")
[ "$without" = 3 ] || fail "runs without failures lacking the telemetry: $without, expected 3"
failed=$(query f.sqlite "SELECT sum(json_extract(extras, '$.robots_failed')) FROM runs")
[ "${failed%.*}" -gt 0 ] || fail "no robot failed in the whole sweep"

# The report: completion against the failure-rate axis (skipped without the Python packages).
if ! /usr/bin/python3 -c "import numpy, scipy, pandas, matplotlib" 2> /dev/null; then
  echo "SKIP: report needs python3-numpy, -scipy, -pandas, -matplotlib"
  exit 77
fi
"$bin" report f.sqlite --out report > report.log 2>&1 || { cat report.log; fail "report failed"; }
[ -s report/axis_rate_per_hour_all.png ] || fail "no completion figure against the failure rate"
grep -q 'axis_rate_per_hour_all.png' report/report.md || fail "report.md does not show the figure"
for rate in 0.0 2.0 8.0; do
  grep -q "^$rate,cpfa,completion_s,3," report/axis_rate_per_hour.csv ||
    fail "no completion_s row for rate $rate in axis_rate_per_hour.csv"
done
grep -q ',extras.robots_failed,' report/axis_rate_per_hour.csv ||
  fail "the failure telemetry is not among the report's measures"
echo "PASS: failure-rate sweep stores the failure telemetry and the report plots completion on it"
