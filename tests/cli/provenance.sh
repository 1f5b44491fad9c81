#!/bin/bash
# Provenance: every store records the build that wrote it (meta build_*, builds, run_builds);
# resuming a sweep that another build started is refused (exit 2, nothing written) unless
# --allow-other-build, and the report then says that the sweep mixes builds.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$1 root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$bin" --version > version.txt
grep -Eq '^swarmforage [0-9.]+ \(git [^,]+, [^,]+ [0-9.]+, [A-Za-z]+(, MPI)?\)$' version.txt ||
  fail "--version: $(head -1 version.txt)"
grep -q '^flags: ' version.txt || fail "--version names no flags"
git_describe=$(sed -E 's/.*\(git ([^,]+),.*/\1/;q' version.txt)

"$bin" sweep "$root/tests/bad_inputs/sweep/good.toml" --db s.sqlite --quiet 2> /dev/null
for key in build_version build_git build_compiler build_type build_flags; do
  [ -n "$(query s.sqlite "SELECT value FROM meta WHERE key = '$key'")" ] || fail "meta lacks $key"
done
[ "$(query s.sqlite "SELECT value FROM meta WHERE key = 'build_git'")" = "$git_describe" ] ||
  fail "meta build_git differs from --version"
[ "$(query s.sqlite "SELECT COUNT(*) FROM builds")" = 1 ] || fail "expected one builds row"
total=$(query s.sqlite "SELECT COUNT(*) FROM runs")
[ "$total" -ge 3 ] || fail "expected at least 3 runs, got $total"
[ "$(query s.sqlite "SELECT COUNT(*) FROM run_builds")" = "$total" ] || fail "runs not marked"

# Another build wrote the runs; all but two of them are missing, so a resume would write.
/usr/bin/python3 - s.sqlite <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
db.execute("UPDATE builds SET git = 'v0.0-other'")
for table in ("milestones", "pickups", "deliveries", "run_builds", "runs"):
    db.execute(f"DELETE FROM {table} WHERE run_id > 2")
db.commit()
PY
dump s.sqlite "${sweep_tables[@]}" "builds:build_id" "run_builds:run_id" > before.txt
status=0
"$bin" sweep "$root/tests/bad_inputs/sweep/good.toml" --db s.sqlite --quiet 2> err.txt || status=$?
[ "$status" = 2 ] || fail "resume by another build: exit $status, expected 2"
[ "$(wc -l < err.txt)" = 1 ] || fail "resume by another build: not one line: $(cat err.txt)"
grep -q "2 run(s) of sweep 'good' come from another build, swarmforage .*(git v0.0-other" err.txt ||
  fail "resume by another build: $(cat err.txt)"
grep -q -- "--allow-other-build" err.txt || fail "the refusal does not name --allow-other-build"
dump s.sqlite "${sweep_tables[@]}" "builds:build_id" "run_builds:run_id" > after.txt
diff before.txt after.txt > /dev/null || fail "a refused resume changed the store"

"$bin" sweep "$root/tests/bad_inputs/sweep/good.toml" --db s.sqlite --quiet --allow-other-build \
  2> err.txt || fail "--allow-other-build: $(cat err.txt)"
grep -q "^warning: .*the sweep now mixes builds" err.txt || fail "no warning: $(cat err.txt)"
[ "$(query s.sqlite "SELECT COUNT(*) FROM builds")" = 2 ] || fail "expected two builds rows"
[ "$(query s.sqlite "SELECT COUNT(DISTINCT build_id) FROM run_builds")" = 2 ] ||
  fail "runs are not marked with their builds"
[ "$(query s.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")" = "$total" ] ||
  fail "not resumed"

# The same build again: nothing to warn about (every run already done).
"$bin" sweep "$root/tests/bad_inputs/sweep/good.toml" --db s.sqlite --quiet 2> err.txt ||
  fail "a finished sweep: $(cat err.txt)"

"$bin" report s.sqlite --out rep > /dev/null 2> report.err || fail "report: $(cat report.err)"
grep -q "come from 2 builds of swarmforage (2 run(s) from swarmforage .*v0.0-other.*; $((total - 2)) run(s)" \
  rep/report.md || fail "the report does not say that the sweep mixes builds"
echo "PASS: provenance recorded, other builds refused or marked"
