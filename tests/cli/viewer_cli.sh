#!/usr/bin/env bash
# `swarmforage frames` and `run --replay` from the command line: files, formats, sizes,
# determinism and bad input (exit 2 with one line).
# Usage: viewer_cli.sh SWARMFORAGE_BINARY REPO_ROOT
set -euo pipefail
bin=$(realpath "$1")
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# PNG signature and IHDR size (width = height = $2).
check_png() {
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$1 is not a PNG"
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
  [ "$w" = "$2" ] && [ "$h" = "$2" ] || fail "$1 is ${w}x${h}, expected $2x$2"
}

# Frames at three times, PNG and SVG.
"$bin" frames --set arena.size_m=10 --seed 5 --at 0.25m,90s,2min --out "$work/a" --width 300 >"$work/a.out"
for stem in frame_000015.00s frame_000090.00s frame_000120.00s; do
  check_png "$work/a/$stem.png" 300
  grep -q "<svg" "$work/a/$stem.svg" || fail "$stem.svg is not SVG"
  grep -q "$stem.png" "$work/a.out" || fail "frames did not report $stem.png"
done
[ "$(ls "$work/a" | wc -l)" = 6 ] || fail "expected 6 files in $work/a"

# Same seed, same pictures; another seed, other pictures.
"$bin" frames --set arena.size_m=10 --seed 5 --at 90s --out "$work/b" --width 300 >/dev/null
cmp -s "$work/a/frame_000090.00s.png" "$work/b/frame_000090.00s.png" || fail "frames are not deterministic"
"$bin" frames --set arena.size_m=10 --seed 6 --at 90s --out "$work/c" --width 300 >/dev/null
cmp -s "$work/a/frame_000090.00s.png" "$work/c/frame_000090.00s.png" && fail "seed does not change the frame"

# Bad input: exit 2, one line on stderr, nothing written.
expect_bad() {
  local rc=0
  "$bin" frames "$@" 2>"$work/err" >/dev/null || rc=$?
  [ "$rc" = 2 ] || fail "frames $* exited $rc, expected 2"
  [ "$(wc -l <"$work/err")" = 1 ] || fail "frames $*: expected one error line, got: $(cat "$work/err")"
}
expect_bad --at 2x --out "$work/bad"
expect_bad --at 1m,,2m --out "$work/bad"
expect_bad --at 10 --out "$work/bad"
expect_bad --at 1m --out "$work/bad" --width 10
[ ! -e "$work/bad" ] || fail "a rejected frames command created its output directory"
grep -q "bad time" <("$bin" frames --at 2x --out "$work/bad" 2>&1 || true) || fail "no 'bad time' message"

# A full paper-setup run (14 x 14 m, 48 resources, 16 robots) recorded every 8 ticks.
"$bin" run --replay "$work/full.html" -q
size=$(stat -c %s "$work/full.html")
echo "full paper-setup replay page: $size bytes"
[ "$size" -lt 10000000 ] || fail "replay page is $size bytes (>= 10 MB)"
grep -q "window.sfViewer" "$work/full.html" || fail "replay page lacks the player"
if grep -Eq "(src|href)=\"(https?:)?//" "$work/full.html"; then fail "replay page references the network"; fi
rc=0
"$bin" run --replay "$work/x.html" --replay-every-ticks 0 -q 2>/dev/null || rc=$?
[ "$rc" = 2 ] || fail "--replay-every-ticks 0 exited $rc, expected 2"
echo "viewer CLI checks passed"
