#!/usr/bin/env bash
# `make demo`: one default run, then a reduced paper sweep (Experiment II, 3 replicates)
# with its report and an ARPC replay. Everything goes to demo-out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/swarmforage
out=demo-out
mkdir -p "$out"

echo "== One run of the default configuration (paper Experiment II setup, CPFA) =="
"$bin" run

echo
echo "== Reduced paper sweep: Experiment II (CPFA, GPFA, ARPC x 3 distributions), 3 replicates =="
"$bin" sweep experiments/paper/exp2.toml --db "$out/exp2.sqlite" --replicates 3

echo
echo "== Report =="
"$bin" report "$out/exp2.sqlite" --out "$out/report"

if "$bin" run --help 2>/dev/null | grep -q -- "--replay"; then
  echo
  echo "== Replay of an ARPC run (10 x 10 m) =="
  "$bin" run --set swarm.algorithm=arpc --set arena.size_m=10 --replay "$out/arpc-replay.html" -q
  echo "replay: $out/arpc-replay.html"
fi

echo
echo "Report written to $(pwd)/$out/report/report.html"
