#!/bin/bash
# Output files (docs/robustness.md "Outputs"): written through symbolic links (the link stays),
# "-" and /dev/stdout are standard output (never replaced), character devices are written in
# place, a replaced file keeps its mode, no temporary file is left, a file named like an old
# temporary file is never touched, and a report folder always holds one whole report.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
root=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$root/tests/bad_inputs/exp/good.toml" exp.toml
cp "$root/tests/bad_inputs/sweep/good.toml" sweep.toml

no_temporaries() { ! find . -name '.*.partial' -o -name '*.report-*' | grep -q . || fail "$1: temporary files left: $(find . -name '.*.partial' -o -name '*.report-*')"; }

# --- run --events / --replay through links, to standard output -----------------------------------
"$bin" run exp.toml --events plain.csv --quiet
head -1 plain.csv | grep -q '^time_s,kind,robot' || fail "events CSV header"
ln -s targets/events.csv link.csv
mkdir targets
"$bin" run exp.toml --events link.csv --quiet
[ -L link.csv ] || fail "--events replaced its symbolic link"
cmp plain.csv targets/events.csv || fail "--events did not write through the link"
ln -s targets/new.html dangling.html  # a link to a file that does not exist yet
"$bin" run exp.toml --replay dangling.html --quiet
[ -L dangling.html ] && grep -q "window.sfViewer" targets/new.html || fail "--replay through a dangling link"
ln -s /dev/stdout to_stdout.csv
"$bin" run exp.toml --events to_stdout.csv --quiet > via_link.csv
[ -L to_stdout.csv ] || fail "a link to /dev/stdout was replaced"
cmp plain.csv via_link.csv || fail "--events through a link to /dev/stdout"
"$bin" run exp.toml --events /dev/stdout > via_dev.csv
cmp plain.csv via_dev.csv || fail "--events /dev/stdout: the CSV, and nothing else, on stdout"
"$bin" run exp.toml --events - > dash.csv
cmp plain.csv dash.csv || fail "--events -: the CSV, and nothing else, on stdout"
"$bin" run exp.toml --replay - > dash.html
grep -q "window.sfViewer" dash.html && ! grep -q "swarmforage run:" dash.html || fail "--replay -"
"$bin" run exp.toml --events /dev/null --quiet || fail "--events /dev/null"
echo "old" > kept.csv && chmod 640 kept.csv
"$bin" run exp.toml --events kept.csv --quiet
[ "$(stat -c %a kept.csv)" = 640 ] || fail "a replaced output lost its mode ($(stat -c %a kept.csv))"
cmp plain.csv kept.csv || fail "kept.csv not replaced"
echo "someone's notes" > .events.csv.partial  # the temporary name older versions used
"$bin" run exp.toml --events events.csv --quiet
[ "$(cat .events.csv.partial)" = "someone's notes" ] || fail "a file named like a temporary was touched"
rm .events.csv.partial
no_temporaries run
echo "ok: run outputs through links, to standard output, mode kept, no temporaries"

# --- evolve --best-out through a link -------------------------------------------------------------
ln -s targets/best.toml best_link.toml
"$bin" evolve "$root/experiments/evolve/toy.toml" --db evolve.sqlite --generations 2 --trials 1 \
  --best-out best_link.toml --quiet > best_stdout.toml
[ -L best_link.toml ] && cmp best_stdout.toml targets/best.toml || fail "--best-out through a link"
no_temporaries evolve
echo "ok: --best-out through a link"

# --- export: CSV files through links, one snapshot ------------------------------------------------
"$bin" sweep sweep.toml --db s.sqlite --quiet 2> /dev/null
mkdir csv && ln -s ../targets/runs.csv csv/runs.csv
"$bin" export s.sqlite --csv csv > /dev/null
[ -L csv/runs.csv ] && [ "$(grep -c . targets/runs.csv)" = 5 ] || fail "export through a link"
echo "notes" > csv/.runs.csv.partial
"$bin" export s.sqlite --csv csv > /dev/null
[ "$(cat csv/.runs.csv.partial)" = notes ] || fail "export touched a file named like a temporary"
rm csv/.runs.csv.partial
no_temporaries export
echo "ok: export through links"

# --- report: one whole report, replaced as a whole -----------------------------------------------
cat > counts.toml <<'TOML'
[swarm]
robots = 4
[arena]
size_m = 6
[run]
max_time_s = 200
[sweep]
name = "counts"
replicates = 2
[sweep.axes]
"resources.count" = [4, 8]
"swarm.algorithm" = ["cpfa", "ddsa"]
TOML
"$bin" sweep counts.toml --db counts.sqlite --quiet 2> /dev/null
"$bin" report s.sqlite --out rep > /dev/null
ls rep > first.txt
grep -q "exp2_milestones" first.txt || fail "first report: no Experiment II figures"
"$bin" report counts.sqlite --out rep > /dev/null
ls rep > second.txt
grep -q "exp2_milestones" second.txt && fail "the second report kept the first one's figures (two reports mixed)"
grep -q "exp1_boxplot" second.txt || fail "second report: no Experiment I figures"
mkdir real_rep && ln -s real_rep rep_link
"$bin" report s.sqlite --out rep_link > /dev/null
[ -L rep_link ] && [ -s real_rep/report.html ] || fail "report --out through a link"
mkdir empty_rep
"$bin" report s.sqlite --out empty_rep > /dev/null
[ -s empty_rep/report.html ] || fail "report into an empty folder"
no_temporaries report
# A store with a sweep but no finished run yet: a report that says so, not a traceback.
cp s.sqlite none.sqlite
query none.sqlite "SELECT 1" > /dev/null
/usr/bin/python3 -c "import sqlite3; db = sqlite3.connect('none.sqlite'); db.execute('DELETE FROM milestones'); db.execute('DELETE FROM pickups'); db.execute('DELETE FROM deliveries'); db.execute('DELETE FROM runs'); db.commit()"
"$bin" report none.sqlite --out none_rep > none.out 2> none.err || { cat none.err; fail "report without runs"; }
[ ! -s none.err ] && grep -q "no finished runs" none_rep/report.md || fail "report without runs: $(cat none.err)"
echo "PASS: outputs through links and to standard output, reports replaced whole"
