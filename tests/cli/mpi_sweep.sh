#!/bin/bash
# `swarmforage sweep` under mpirun (3 ranks on localhost): the store equals the threaded
# runner's apart from wall_s; a worker killed mid-sweep fails the job with nothing finished
# lost, a hung worker is noticed by rank 0's heartbeat timeout, and a resume under MPI
# completes both stores identically; -np 1 runs locally.
# $1 = swarmforage binary, $2 = repository root.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/common.bash"
bin=$1
# A build without the MPI runner (SF_MPI=AUTO without Open MPI) skips; make test requires it.
"$bin" --version | grep -q ', MPI)$' || { echo "SKIP: $bin was built without MPI"; exit 77; }
command -v mpirun > /dev/null || { echo "FAIL: mpirun not found (Debian: openmpi-bin)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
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

# 1. Same store as the threaded runner, at 1 and 2 threads per worker rank; -np 1 = local.
"$bin" sweep tiny.toml --db threads.sqlite --jobs 2 --quiet 2> threads.log
mpi -np 3 "$bin" sweep tiny.toml --db mpi.sqlite 2> mpi.log || { cat mpi.log; fail "mpirun sweep"; }
grep -q "tiny: MPI: 2 MPI worker rank(s)" mpi.log || { cat mpi.log; fail "did not run on MPI ranks"; }
grep -q "tiny: 16/16 runs done" mpi.log || { cat mpi.log; fail "no summary line"; }
same_store threads.sqlite mpi.sqlite "np 3"
mpi -np 3 "$bin" sweep tiny.toml --db mpi2.sqlite --jobs 2 --quiet 2> mpi2.log || { cat mpi2.log; fail "np 3 jobs 2"; }
same_store threads.sqlite mpi2.sqlite "np 3 --jobs 2"
mpi -np 1 "$bin" sweep tiny.toml --db one.sqlite --quiet 2> one.log || { cat one.log; fail "np 1"; }
grep -q "MPI:" one.log && fail "np 1 should run locally"
same_store threads.sqlite one.sqlite "np 1"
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
wait_stored killed.log "$total" 5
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
same_store long_ref.sqlite killed.sqlite "killed worker + MPI resume"

# 4. A hung worker (SIGSTOP): rank 0's heartbeat timeout ends the job with a message.
SWARMFORAGE_MPI_TIMEOUT_S=2 "${mpirun_cmd[@]}" -x SWARMFORAGE_MPI_TIMEOUT_S -np 3 "$bin" sweep long.toml \
  --db hung.sqlite > /dev/null 2> hung.log &
mpirun_pid=$!
worker=$(rank_pid "$mpirun_pid" 2) || fail "rank 2 not found"
wait_stored hung.log "$total" 5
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
same_store long_ref.sqlite hung.sqlite "hung worker + MPI resume"
echo "PASS: MPI stores equal the threaded ones; killed at $done_runs/$total and hung at" \
  "$hung_done/$total, both resumed to identical stores"
