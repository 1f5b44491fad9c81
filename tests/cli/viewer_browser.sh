#!/usr/bin/env bash
# The replay page in real headless Chromium (Debian /usr/bin/chromium via playwright-core):
# loads without console errors, Play advances time, a layer toggle changes the pixels,
# scrubbing to the end shows every resource delivered. Installs playwright-core with npm
# into the repo's node_modules when missing.
# Usage: viewer_browser.sh SWARMFORAGE_BINARY REPO_ROOT   (SF_SCREENSHOTS=DIR keeps screenshots)
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
root=$(realpath "$2")
need_browser "$root"
cd "$root"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A small run that finishes (every resource delivered). ARPC when it is built in, so the
# page also shows clusters; otherwise CPFA.
run_small() {
  "$bin" run --set swarm.algorithm="$1" --set arena.size_m=6 --set resources.count=12 --seed 3 \
    --replay "$work/run.html" --replay-every-ticks 8 -q
}
if ! run_small arpc 2>"$work/err"; then
  echo "note: ARPC run failed ($(head -n1 "$work/err")); testing a CPFA replay"
  run_small cpfa || fail "swarmforage run --replay failed"
fi
[ -s "$work/run.html" ] || fail "no replay page written"

shots=()
if [ -n "${SF_SCREENSHOTS:-}" ]; then shots=(--screenshots "$SF_SCREENSHOTS" --at "30,120,600"); fi
node tests/browser/replay.test.mjs "$work/run.html" --all-delivered "${shots[@]}"
