#!/usr/bin/env bash
# Re-measures GPFA against the paper (docs/fidelity.md "GPFA", Measured): the paper's three
# sweeps (experiments/paper/exp{1,2,3}.toml, 50 replicates each) once with the defaults (the
# chosen reading: 3 x 3 cells over the arena) and once with the former 1 m grid
# (gpfa.grid=fixed-size), then the tables of the closing note from the stores.
#
#   scripts/measure_gpfa.sh [OUT_DIR] [JOBS]     (defaults: out/gpfa-measure, 2)
#   SWARMFORAGE=path/to/swarmforage scripts/measure_gpfa.sh ...
#
# A store that already holds its sweep is resumed (finished runs are kept), so a re-run after an
# interruption only runs what is missing; delete OUT_DIR to measure from scratch (e.g. after a
# change to the simulator). About 1-3 minutes per sweep on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/gpfa-measure}
jobs=${2:-2}
bin=${SWARMFORAGE:-build/swarmforage}
mkdir -p "$out"
for exp in 1 2 3; do
  "$bin" sweep "experiments/paper/exp$exp.toml" --db "$out/exp$exp.sqlite" --jobs "$jobs" --quiet
  "$bin" sweep "experiments/paper/exp$exp.toml" --db "$out/exp$exp-grid1m.sqlite" --jobs "$jobs" \
    --quiet --set gpfa.grid=fixed-size
done
/usr/bin/python3 scripts/gpfa_tables.py "$out"
