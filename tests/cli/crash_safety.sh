#!/bin/bash
# Crash safety of the result store (complements sweep_kill.sh, which kills once at 20 %):
#  1. kill -9 one sweep again and again at pseudo-random points (run counts and delays from
#     a fixed-seed LCG, so the schedule is the same on every run and on any machine speed),
#     resuming each time: after every kill the store passes integrity_check and holds one
#     sweep row and whole runs only; the finished store equals an uninterrupted one (apart
#     from wall_s).
#  2. disk full (a file-size limit, and a tiny tmpfs when this user may mount one): the sweep
#     stops with one clear line naming the store, the finished runs stay intact and the
#     sweep resumes to the same result once there is space.
#  3. a read-only store: refused up front (exit 2), the file unchanged.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$(realpath "$1")
work=$(mktemp -d)
mounted=""
cleanup() {
  [ -z "$mounted" ] || umount "$mounted" 2> /dev/null || true
  chmod -R u+w "$work" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"

# About 25 ms of CPU per run, about 1 s for the 60 on two threads (Release build): long
# enough for the kills to land mid-sweep. Smaller runs finish between two polls of the store.
cat > crash.toml <<'TOML'
[swarm]
robots = 16
[arena]
size_m = 14
[resources]
count = 32
[run]
max_time_s = 8000
[sweep]
name = "crash"
seed = 4242
replicates = 20
[sweep.axes]
"resources.distribution" = ["clustered", "powerlaw", "random"]
TOML
total=60

# Prints the number of done runs; fails unless the store is sound: integrity_check, at most
# one sweep row, no run twice, every stored run whole (20 milestones, one pickups row per
# picked-up resource, one deliveries row per delivered one). A missing or empty file is a
# store the kill hit before its first commit: 0 runs.
check_store() {
  /usr/bin/python3 - "$1" <<'PY'
import os, sqlite3, sys
path = sys.argv[1]
if not os.path.exists(path) or os.path.getsize(path) == 0:
    print(0); sys.exit(0)
db = sqlite3.connect(path)
problems = []
if db.execute("PRAGMA integrity_check").fetchone()[0] != "ok":
    problems.append("integrity_check failed")
tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
if "runs" not in tables:
    print(0); sys.exit(0)
if db.execute("SELECT COUNT(*) FROM sweeps").fetchone()[0] > 1:
    problems.append("more than one sweep row")
if db.execute("SELECT COUNT(*) FROM (SELECT run_index FROM runs GROUP BY sweep_id, run_index "
              "HAVING COUNT(*) > 1)").fetchone()[0]:
    problems.append("a run stored twice")
partial = db.execute("""SELECT COUNT(*) FROM runs r WHERE
  (SELECT COUNT(*) FROM milestones m WHERE m.run_id = r.run_id) != 20 OR
  (SELECT COUNT(*) FROM pickups p WHERE p.run_id = r.run_id) != r.picked_up OR
  (SELECT COUNT(*) FROM deliveries d WHERE d.run_id = r.run_id) != r.collected""").fetchone()[0]
if partial:
    problems.append(f"{partial} half-written runs")
if db.execute("SELECT COUNT(*) FROM runs WHERE status != 'done'").fetchone()[0]:
    problems.append("runs not 'done'")
if problems:
    print("; ".join(problems)); sys.exit(1)
print(db.execute("SELECT COUNT(*) FROM runs").fetchone()[0])
PY
}

"$bin" sweep crash.toml --db reference.sqlite --jobs 2 --quiet 2> reference.log ||
  { cat reference.log; fail "reference sweep"; }
[ "$(check_store reference.sqlite)" = "$total" ] || fail "reference store incomplete"

# --- 1. repeated kill -9 at pseudo-random points -----------------------------------------------
# The points come from a fixed-seed LCG, not the clock: kill k waits until the store holds a
# pseudo-random number of runs (the first kill: none, so it hits start-up and the creation of
# the store), then a pseudo-random 0-39 ms more, so it lands anywhere within a run or a commit.
lcg=20251
next_random() {
  lcg=$(( (lcg * 1103515245 + 12345) % 2147483648 ))
  random=$(( lcg / 65536 ))
}
stored_runs() {  # runs in the store; 0 while it does not exist or cannot be read yet
  local count
  [ -s "$1" ] && count=$(sqlite3 -readonly "$1" "SELECT COUNT(*) FROM runs" 2> /dev/null) &&
    echo "${count:-0}" || echo 0
}
kills=0 landed=0 previous=0 schedule=""
for attempt in 1 2 3 4 5 6 7 8; do
  target=0
  if [ "$attempt" -gt 1 ]; then
    next_random
    target=$(( previous + 1 + random % (total / 4) ))
    [ "$target" -lt "$total" ] || target=$((total - 1))
  fi
  next_random
  extra_ms=$(( random % 40 ))
  "$bin" sweep crash.toml --db killed.sqlite --jobs 2 --quiet 2> "attempt$attempt.log" &
  pid=$!
  while kill -0 "$pid" 2> /dev/null && [ "$(stored_runs killed.sqlite)" -lt "$target" ]; do
    sleep 0.02
  done
  sleep "$(printf '0.%03d' "$extra_ms")"
  kill -9 "$pid" 2> /dev/null || true
  status=0
  wait "$pid" 2> /dev/null || status=$?
  # 137: killed. 0: the sweep finished before the signal arrived (it may already have been
  # exiting when kill found it). Anything else is a failure of the sweep itself.
  if [ "$status" = 137 ]; then
    kills=$((kills + 1))
  elif [ "$status" != 0 ]; then
    cat "attempt$attempt.log"; fail "attempt $attempt: sweep failed (exit $status)"
  fi
  done_runs=$(check_store killed.sqlite) || fail "after kill $attempt (target $target): $done_runs"
  [ "$done_runs" -ge "$previous" ] || fail "kill $attempt lost runs ($previous -> $done_runs)"
  [ "$done_runs" -gt "$previous" ] && [ "$done_runs" -lt "$total" ] && landed=$((landed + 1))
  schedule+=" $target+${extra_ms}ms:$done_runs"
  previous=$done_runs
  [ "$done_runs" -lt $((total - 1)) ] || break
done
echo "kills at (target runs + delay: runs stored)$schedule"
"$bin" sweep crash.toml --db killed.sqlite --jobs 2 --quiet 2> resumed.log ||
  { cat resumed.log; fail "final resume"; }
[ "$(check_store killed.sqlite)" = "$total" ] || fail "resumed store incomplete"
same_store reference.sqlite killed.sqlite "after $kills kills"
[ "$landed" -ge 3 ] || fail "only $landed of $kills kills landed mid-sweep"
echo "ok: $kills kills ($landed mid-sweep), resumed store identical to the uninterrupted one"

# --- 2. disk full ------------------------------------------------------------------------------
# expect_disk_full DB LOG: the sweep failed with one line naming the store and the disk
# problem, the runs it stored are whole, and a resume with space finishes the same store.
expect_disk_full() {
  local db=$1 log=$2 what=$3
  [ "$(grep -c . "$log")" = 1 ] || { cat "$log"; fail "$what: expected one line on stderr"; }
  grep -q "$db" "$log" && grep -qiE 'disk|full' "$log" ||
    { cat "$log"; fail "$what: message lacks the store name or the disk problem"; }
  grep -qE 'terminate called|Sanitizer|Aborted' "$log" && fail "$what: crashed"
  stored=$(check_store "$db") || fail "$what: $stored"
  [ "$stored" -lt "$total" ] || fail "$what: the limit never hit"
}

# A file-size limit (RLIMIT_FSIZE; SIGXFSZ ignored so writes fail with EFBIG): works anywhere.
status=0
(
  trap '' XFSZ
  ulimit -f 160  # KiB: the -wal file reaches it after a dozen runs
  exec "$bin" sweep crash.toml --db limited.sqlite --jobs 2 --quiet
) 2> limited.log || status=$?
[ "$status" != 0 ] || fail "file-size limit: the sweep succeeded"
expect_disk_full limited.sqlite limited.log "file-size limit"
echo "ok: file-size limit stopped the sweep after $stored runs: $(cat limited.log)"
"$bin" sweep crash.toml --db limited.sqlite --jobs 2 --quiet 2> limited-resume.log ||
  { cat limited-resume.log; fail "resume after the file-size limit"; }
same_store reference.sqlite limited.sqlite "file-size limit"

# A real full file system (ENOSPC), when this user may mount a tmpfs.
mkdir tiny
if mount -t tmpfs -o size=256k tmpfs tiny 2> /dev/null; then
  mounted=$work/tiny
  status=0
  "$bin" sweep crash.toml --db tiny/full.sqlite --jobs 2 --quiet 2> full.log || status=$?
  [ "$status" != 0 ] || fail "tmpfs: the sweep succeeded on a 256 KiB file system"
  expect_disk_full tiny/full.sqlite full.log "full tmpfs"
  echo "ok: full file system stopped the sweep after $stored runs: $(cat full.log)"
  mount -o remount,size=16m tiny
  "$bin" sweep crash.toml --db tiny/full.sqlite --jobs 2 --quiet 2> full-resume.log ||
    { cat full-resume.log; fail "resume on the enlarged tmpfs"; }
  same_store reference.sqlite tiny/full.sqlite "full tmpfs"
  umount tiny && mounted=""
else
  echo "skip: cannot mount a tmpfs here (not root); the file-size limit covers disk full"
fi

# --- 3. read-only store ------------------------------------------------------------------------
"$bin" sweep crash.toml --db partial.sqlite --jobs 2 --replicates 2 --quiet 2> /dev/null
cp partial.sqlite readonly.sqlite && chmod 444 readonly.sqlite
sum_before=$(sha256sum readonly.sqlite)
runner=()
[ "$(id -u)" = 0 ] &&
  runner=(setpriv --bounding-set=-dac_override,-dac_read_search,-fowner --inh-caps=-all)
status=0
"${runner[@]}" "$bin" sweep crash.toml --db readonly.sqlite --jobs 2 --replicates 3 2> ro.log ||
  status=$?
[ "$status" = 2 ] || { cat ro.log; fail "read-only store: exit $status, expected 2"; }
[ "$(grep -c . ro.log)" = 1 ] && grep -q "readonly.sqlite: the store is read-only" ro.log ||
  { cat ro.log; fail "read-only store: unclear message"; }
[ "$(sha256sum readonly.sqlite)" = "$sum_before" ] || fail "read-only store was modified"
[ ! -e readonly.sqlite-wal ] && [ ! -e readonly.sqlite-shm ] || fail "read-only store: side files left"
echo "ok: read-only store refused: $(cat ro.log)"
echo "PASS"
