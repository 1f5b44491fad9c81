#!/usr/bin/env bash
# `make paper`: the paper's three experiments at its 50 replicates (2250 + 450 + 750 runs) into
# one store, then one combined report with the paper's claims checked. Everything goes to
# paper-out/ (PAPER_OUT); the seconds each step took go to paper-out/time.txt. A store left by
# an earlier or interrupted `make paper` is resumed: only missing runs are simulated.
# Usage: scripts/paper.sh [JOBS] [REPLICATES]   (defaults: nproc, 50)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD:-build}/swarmforage
jobs=${1:-$(nproc)}
replicates=${2:-50}
out=${PAPER_OUT:-paper-out}
mkdir -p "$out"
store="$out/paper.sqlite"
log="$out/time.txt"
: > "$log"
now_ms() { echo $(($(date +%s%N) / 1000000)); }
seconds_since() { local ms=$(($(now_ms) - $1)); printf '%d.%d' $((ms / 1000)) $((ms % 1000 / 100)); }
start=$(now_ms)
step() {  # step NAME COMMAND...: runs it and logs its wall time
  local name=$1 t0
  shift
  t0=$(now_ms)
  "$@"
  printf '%-8s %7s s\n' "$name" "$(seconds_since "$t0")" | tee -a "$log"
}
for e in exp1 exp2 exp3; do
  # the first sweep creates the store; the others are added to it
  new=()
  [ -f "$store" ] && [ "$e" != exp1 ] && new=(--force-new-sweep)
  if [ -f "$store" ] && sqlite3 "$store" "SELECT 1 FROM sweeps WHERE name = '$e'" 2>/dev/null | grep -q 1; then
    new=()  # this sweep is already in the store: resume it
  fi
  step "$e" "$bin" sweep "experiments/paper/$e.toml" --db "$store" --jobs "$jobs" \
    --replicates "$replicates" --quiet "${new[@]}"
done
step report "$bin" report "$store" --out "$out/report" --sweep exp1 --sweep exp2 --sweep exp3
printf '%-8s %7s s\n' total "$(seconds_since "$start")" | tee -a "$log"
echo "report: $(pwd)/$out/report/report.html (claims: $out/report/paper_claims.csv)"
