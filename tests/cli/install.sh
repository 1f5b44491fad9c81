#!/bin/bash
# `cmake --install` into a temporary prefix: the binary, the report's Python package, the
# experiment files, a man page per subcommand and bash completion; the installed binary runs a
# sweep and its report from another directory, with the installed analysis package, also once
# the prefix has moved; `cpack -G DEB` packs the same files.
# $1 = swarmforage binary (in its build directory), $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$1 root=$2
build=$(cd "$(dirname "$bin")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || fail "cmake --install"

[ -x "$prefix/bin/swarmforage" ] || fail "no bin/swarmforage"
share=$prefix/share/swarmforage
[ -f "$share/analysis/swarmforage_analysis/__main__.py" ] || fail "no analysis package"
[ -z "$(find "$share/analysis" -name __pycache__)" ] || fail "__pycache__ installed"
for e in exp1 exp2 exp3; do
  [ -f "$share/experiments/paper/$e.toml" ] || fail "no experiments/paper/$e.toml"
done
[ -f "$share/data/argos/manifest.toml" ] || fail "no data/argos/manifest.toml"

# A man page per subcommand, each listing that subcommand's options.
commands=$("$bin" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF {print $1}')
[ -n "$commands" ] || fail "no subcommands in --help"
[ -f "$prefix/share/man/man1/swarmforage.1" ] || fail "no swarmforage.1"
for c in $commands; do
  page=$prefix/share/man/man1/swarmforage-$c.1
  [ -f "$page" ] || fail "no man page for $c"
  grep -q "^\.TH SWARMFORAGE-${c^^} 1" "$page" || fail "$page: no .TH header"
  for option in $("$bin" "$c" --help | grep -oE '^  (-[a-z],)?--[a-z-]+' | sed 's/.*--//'); do
    grep -q -- "\\\\-\\\\-${option//-/\\\\-}" "$page" || fail "$page lacks --$option"
  done
done
if command -v man > /dev/null; then
  MANWIDTH=80 man -l "$prefix/share/man/man1/swarmforage-sweep.1" 2> /dev/null | grep -q -- "--db" ||
    fail "man cannot render swarmforage-sweep.1"
fi

# Bash completion loads and completes subcommands and their options.
completion=$prefix/share/bash-completion/completions/swarmforage
[ -f "$completion" ] || fail "no bash completion"
words=$(bash -c 'source "$1"; complete -p swarmforage > /dev/null || exit 1
  COMP_WORDS=(swarmforage sw); COMP_CWORD=1; _swarmforage; echo "${COMPREPLY[*]}"
  COMP_WORDS=(swarmforage sweep --allow); COMP_CWORD=2; _swarmforage; echo "${COMPREPLY[*]}"' \
  _ "$completion") || fail "the completion script does not load"
[ "$words" = $'sweep\n--allow-other-build' ] || fail "completion gave: $words"

# The installed binary, from elsewhere: a sweep, and its report with the installed package
# (marked, to tell it from the source tree's), before and after moving the prefix.
echo 'open(__import__("os").environ["SF_MARK"], "w").close()' >> \
  "$share/analysis/swarmforage_analysis/__init__.py"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
run_installed() {
  local p=$1
  rm -f mark
  "$p/bin/swarmforage" sweep "$root/tests/bad_inputs/sweep/good.toml" --db "s$2.sqlite" --quiet \
    2> /dev/null || fail "installed sweep ($2)"
  env -u SWARMFORAGE_ANALYSIS SF_MARK="$PWD/mark" "$p/bin/swarmforage" report "s$2.sqlite" \
    --out "rep$2" > /dev/null 2> report.err || fail "installed report ($2): $(cat report.err)"
  [ -f "rep$2/report.html" ] || fail "installed report ($2): no report.html"
  [ -f mark ] || fail "installed report ($2) did not use the installed analysis package"
}
run_installed "$prefix" 1
mv "$prefix" "$work/moved"
run_installed "$work/moved" 2

# The Debian package holds the same files.
if command -v cpack > /dev/null && command -v dpkg-deb > /dev/null; then
  cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/deb" > "$work/cpack.log" 2>&1 ||
    { tail -20 "$work/cpack.log"; fail "cpack -G DEB"; }
  deb=$(ls "$work"/deb/swarmforage_*.deb 2> /dev/null | head -1)
  [ -n "$deb" ] || fail "cpack made no .deb"
  dpkg-deb -c "$deb" > "$work/deb.txt"
  for f in usr/bin/swarmforage usr/share/swarmforage/analysis/swarmforage_analysis/report.py \
           usr/share/man/man1/swarmforage-sweep.1 usr/share/bash-completion/completions/swarmforage; do
    grep -q "\./$f\$" "$work/deb.txt" || fail "the .deb lacks /$f"
  done
  dpkg-deb -f "$deb" Depends | grep -q python3-pandas || fail "the .deb does not depend on python3-pandas"
fi
echo "PASS: install, man pages, completion, report from the prefix, .deb"
