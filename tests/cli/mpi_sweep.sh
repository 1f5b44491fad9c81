#!/bin/bash
# `swarmforage sweep` under mpirun (3 ranks on localhost): the store equals the threaded
# runner's apart from wall_s; a worker killed mid-sweep fails the job with nothing finished
# lost, a hung worker is noticed by rank 0's heartbeat timeout, and a resume under MPI
# completes both stores identically; -np 1 runs locally.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
bin=$1
command -v mpirun > /dev/null || { echo "FAIL: mpirun not found (Debian: openmpi-bin)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
mpirun_cmd=(mpirun --oversubscribe --allow-run-as-root)
mpi() { "${mpirun_cmd[@]}" "$@"; }

cat > tiny.toml <<'TOML'
[swarm]
robots = 4
[arena]
size_m = 4
[run]
max_time_s = 200
[sweep]
name = "tiny"
seed = 3
replicates = 4
[sweep.axes]
"resources.count" = [3, 5]
"swarm.algorithm" = ["cpfa", "gpfa"]
TOML
# About 50-100 ms of CPU per run: long enough to interrupt mid-way.
cat > long.toml <<'TOML'
[swarm]
robots = 16
[arena]
size_m = 14
[resources]
count = 32
[run]
max_time_s = 8000
[sweep]
name = "long"
seed = 99
replicates = 16
[sweep.axes]
"resources.distribution" = ["clustered", "powerlaw", "random"]
TOML
total=48

dump() {  # every table ordered by key, without wall_s
  python3 - "$1" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
tables = [("meta", "key"), ("sweeps", "sweep_id"), ("runs", "run_id"),
          ("milestones", "run_id, kind, fraction"), ("pickups", "run_id, idx"),
          ("deliveries", "run_id, idx")]
for table, order in tables:
    cursor = db.execute(f"SELECT * FROM {table} ORDER BY {order}")
    names = [d[0] for d in cursor.description]
    keep = [i for i, n in enumerate(names) if n != "wall_s"]
    print(table, [names[i] for i in keep])
    for row in cursor:
        print(repr([row[i] for i in keep]))
PY
}
query() { python3 -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute(sys.argv[2]).fetchone()[0])" "$1" "$2"; }
same() {  # same STORE_A STORE_B WHAT
  diff <(dump "$1") <(dump "$2") > diff.txt || { head -20 diff.txt; fail "$3: stores differ"; }
}
whole_runs() {  # every stored run has its 20 milestones and one pickups row per pickup
  [ "$(query "$1" "PRAGMA integrity_check")" = ok ] || fail "$1: integrity_check"
  local partial
  partial=$(query "$1" "SELECT COUNT(*) FROM runs r WHERE
    (SELECT COUNT(*) FROM milestones m WHERE m.run_id = r.run_id) != 20 OR
    (SELECT COUNT(*) FROM pickups p WHERE p.run_id = r.run_id) != r.picked_up")
  [ "$partial" = 0 ] || fail "$1: $partial half-written runs"
}
# rank_pid MPIRUN_PID RANK: the pid of that rank among mpirun's children (localhost).
rank_pid() {
  for _ in $(seq 1 500); do
    for p in $(ps -o pid= --ppid "$1" 2> /dev/null); do
      if tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
        echo "$p"; return 0
      fi
    done
    sleep 0.01
  done
  return 1
}
wait_stored() {  # wait_stored LOG N: until the progress lines report N stored runs
  for _ in $(seq 1 3000); do
    stored=$(grep -oE "[0-9]+/$total runs" "$1" 2> /dev/null | tail -1 | cut -d/ -f1 || true)
    [ "${stored:-0}" -ge "$2" ] && return 0
    sleep 0.02
  done
  fail "$1: never reached $2 stored runs"
}

# 1. Same store as the threaded runner, at 1 and 2 threads per worker rank; -np 1 = local.
"$bin" sweep tiny.toml --db threads.sqlite --jobs 2 --quiet 2> threads.log
mpi -np 3 "$bin" sweep tiny.toml --db mpi.sqlite 2> mpi.log || { cat mpi.log; fail "mpirun sweep"; }
grep -q "tiny: MPI: 2 MPI worker rank(s)" mpi.log || { cat mpi.log; fail "did not run on MPI ranks"; }
grep -q "tiny: 16/16 runs done" mpi.log || { cat mpi.log; fail "no summary line"; }
same threads.sqlite mpi.sqlite "np 3"
mpi -np 3 "$bin" sweep tiny.toml --db mpi2.sqlite --jobs 2 --quiet 2> mpi2.log || { cat mpi2.log; fail "np 3 jobs 2"; }
same threads.sqlite mpi2.sqlite "np 3 --jobs 2"
mpi -np 1 "$bin" sweep tiny.toml --db one.sqlite --quiet 2> one.log || { cat one.log; fail "np 1"; }
grep -q "MPI:" one.log && fail "np 1 should run locally"
same threads.sqlite one.sqlite "np 1"
mpi -np 3 "$bin" sweep tiny.toml --db mpi.sqlite 2> again.log
grep -q "all 16 runs already done" again.log || { cat again.log; fail "MPI resume re-ran runs"; }

# 2. Bad input under MPI: exit 2 from rank 0, nothing written.
sed 's/replicates = 4/replicates = 0/' tiny.toml > bad.toml
status=0
mpi -np 3 "$bin" sweep bad.toml --db bad.sqlite > /dev/null 2> bad.log || status=$?
[ "$status" = 2 ] || { cat bad.log; fail "bad input under MPI: exit $status"; }
grep -q "bad.toml:10: key 'sweep.replicates'" bad.log || { cat bad.log; fail "bad input message"; }
[ ! -e bad.sqlite ] || fail "bad input created a store"

# 3. A worker killed mid-sweep: the job fails, the store keeps whole runs, a resume under MPI
#    finishes it identically to the threaded reference.
"$bin" sweep long.toml --db long_ref.sqlite --jobs 2 --quiet 2> long_ref.log
"${mpirun_cmd[@]}" -np 3 "$bin" sweep long.toml --db killed.sqlite > /dev/null 2> killed.log &
mpirun_pid=$!
worker=$(rank_pid "$mpirun_pid" 1) || fail "rank 1 not found"
wait_stored killed.log 5
kill -9 "$worker"
status=0
wait "$mpirun_pid" || status=$?
[ "$status" != 0 ] || fail "a killed worker must fail the job"
done_runs=$(query killed.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")
echo "worker killed: exit $status after $done_runs of $total runs"
[ "$done_runs" -ge 5 ] && [ "$done_runs" -lt "$total" ] || fail "kill landed at $done_runs/$total"
whole_runs killed.sqlite
mpi -np 3 "$bin" sweep long.toml --db killed.sqlite --quiet 2> resumed.log ||
  { cat resumed.log; fail "resume under MPI"; }
grep -q "($((total - done_runs)) now, 0 failed)" resumed.log ||
  { cat resumed.log; fail "resume did not skip the $done_runs done runs"; }
same long_ref.sqlite killed.sqlite "killed worker + MPI resume"

# 4. A hung worker (SIGSTOP): rank 0's heartbeat timeout ends the job with a message.
SWARMFORAGE_MPI_TIMEOUT_S=2 "${mpirun_cmd[@]}" -x SWARMFORAGE_MPI_TIMEOUT_S -np 3 "$bin" sweep long.toml \
  --db hung.sqlite > /dev/null 2> hung.log &
mpirun_pid=$!
worker=$(rank_pid "$mpirun_pid" 2) || fail "rank 2 not found"
wait_stored hung.log 5
kill -STOP "$worker"
status=0
wait "$mpirun_pid" || status=$?
[ "$status" != 0 ] || fail "a hung worker must fail the job"
grep -q "MPI rank 2 on .* sent nothing for" hung.log || { cat hung.log; fail "no timeout message"; }
grep -q "run the same command to resume" hung.log || { cat hung.log; fail "no resume hint"; }
kill -9 "$worker" 2> /dev/null || true
whole_runs hung.sqlite
hung_done=$(query hung.sqlite "SELECT COUNT(*) FROM runs WHERE status = 'done'")
mpi -np 3 "$bin" sweep long.toml --db hung.sqlite --quiet 2> hung_resumed.log ||
  { cat hung_resumed.log; fail "resume after the hung worker"; }
same long_ref.sqlite hung.sqlite "hung worker + MPI resume"
echo "PASS: MPI stores equal the threaded ones; killed at $done_runs/$total and hung at" \
  "$hung_done/$total, both resumed to identical stores"
