#!/usr/bin/env bash
# scripts/demo.sh [demo|paper]: what `make demo` and `make paper` run. Both install only what
# swarmforage and its report need (scripts/deps.sh runtime) and build only build/swarmforage
# (no tests), printing one line per stage with its time; the output of each stage goes to
# build/demo.log.
#   demo   one default run, a reduced Experiment II sweep (3 replicates), its report and an
#          ARPC replay, in demo-out/; then what was made and what to try next
#   paper  the paper's three experiments with 50 replicates each (3,450 runs) into one store
#          and one report with the paper's claims checked, in paper-out/ (scripts/paper.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-demo}
build=${BUILD:-build}
jobs=${JOBS:-$(nproc)}
bin=$build/swarmforage
log=$build/demo.log
mkdir -p "$build"
: > "$log"
started=$SECONDS

# stage LABEL COMMAND...: runs COMMAND with its output in the log; one line with the time.
stage() {
  local label=$1 start=$SECONDS
  shift
  printf '%-62s' "$label"
  echo "== $label: $*" >> "$log"
  if ! "$@" >> "$log" 2>&1; then
    echo " FAILED after $((SECONDS - start)) s; the end of $log:"
    tail -n 20 "$log"
    exit 1
  fi
  printf '%5d s\n' "$((SECONDS - start))"
}

SF_DEPS_LOG=$build/deps.log scripts/deps.sh runtime
if [ ! -f "$build/build.ninja" ]; then  # an existing build (make build) is used as it is
  stage "configure: $build (Release, no tests)" cmake -S . -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DSF_BUILD_TESTS=OFF -DSF_BUILD_BENCH=OFF
fi
stage "build: $bin alone, -j $jobs" cmake --build "$build" --target swarmforage -j "$jobs"

if [ "$mode" = paper ]; then  # the sweeps, the combined report and its claims: scripts/paper.sh
  BUILD=$build scripts/paper.sh "$jobs"
  echo "paper: done in $((SECONDS - started)) s; the report is paper-out/report/report.html"
  exit 0
fi

out=demo-out
mkdir -p "$out"
echo "run: one run of the default configuration (paper Experiment II setup, CPFA):"
"$bin" run | sed 's/^/    /'
stage "sweep: Experiment II, 3 replicates -> $out/exp2.sqlite" \
  "$bin" sweep experiments/paper/exp2.toml --db "$out/exp2.sqlite" --replicates 3 --quiet
stage "report: $out/report/" "$bin" report "$out/exp2.sqlite" --out "$out/report"
stage "replay: one ARPC run (10 x 10 m) -> $out/arpc-replay.html" \
  "$bin" run --set swarm.algorithm=arpc --set arena.size_m=10 --replay "$out/arpc-replay.html" -q

cat <<TEXT

make demo finished in $((SECONDS - started)) s. In $(pwd)/$out/:
  exp2.sqlite        the result store: 27 runs (CPFA, GPFA, ARPC x 3 distributions, 3
                     replicates each), one SQLite file (docs/store-schema.md)
  report/report.html the report of that store: figures, tables and tests as in the paper
                     (also report.md, PNG/SVG figures, CSV tables; docs/report.md)
  arpc-replay.html   one ARPC run to watch in any browser, no network needed (docs/viewer.md)

WARNING: 3 replicates per cell are far too few for conclusions: the paper used 50, and
the report's tests and intervals on 3 runs mean little.

Next:
  make paper                                          the paper's three experiments, 50 replicates (3,450 runs)
  $bin sweep my-sweep.toml --db my.sqlite    a sweep of your own (docs/sweeps.md), then
  $bin report my.sqlite --out my-report/     its report
  $bin run --set swarm.algorithm=arpc --replay run.html   a replay of your own
  $bin --help, $bin run --print-config    every command, every key
TEXT
