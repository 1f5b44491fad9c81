#!/usr/bin/env bash
# A report in real headless Chromium (Debian /usr/bin/chromium via playwright-core), from real
# sweeps: a sweep over swarm.robots (4, 8, 16, 32 robots x CPFA and ARPC) and the paper's
# Experiment II at 2 replicates, in one report. The page must fit a 1400 px window (no
# horizontal overflow), put the paper's claims first and the metadata last, and the robots
# sweep must get completion against robots with 95 % bands. Installs playwright-core with npm
# into the repo's node_modules when missing.
# Usage: report_browser.sh SWARMFORAGE_BINARY REPO_ROOT   (SF_SCREENSHOTS=DIR keeps a screenshot)
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
root=$(realpath "$2")
need_browser "$root"
cd "$root"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/robots.toml" <<'TOML'
[arena]
size_m = 8.0
[resources]
count = 16
[run]
max_time_s = 2000.0
[sweep]
name = "robots"
seed = 19
replicates = 3
[sweep.axes]
"swarm.robots" = [4, 8, 16, 32]
"swarm.algorithm" = ["cpfa", "arpc"]
TOML
"$bin" sweep "$work/robots.toml" --db "$work/store.sqlite" --jobs 2 --quiet
"$bin" sweep experiments/paper/exp2.toml --db "$work/store.sqlite" --replicates 2 --jobs 2 \
  --quiet --force-new-sweep
"$bin" report "$work/store.sqlite" --out "$work/report" --sweep robots --sweep exp2 \
  || fail "swarmforage report failed"
[ -s "$work/report/robots/axis_robots_all.png" ] || fail "no completion-vs-robots figure"
grep -q "Number of robots: every measure" "$work/report/report.md" || fail "no robots section"

shot=()
if [ -n "${SF_SCREENSHOTS:-}" ]; then mkdir -p "$SF_SCREENSHOTS"; shot=(--screenshot "$SF_SCREENSHOTS/report.png"); fi
node tests/browser/report.test.mjs "$work/report/report.html" --claims "${shot[@]}"
