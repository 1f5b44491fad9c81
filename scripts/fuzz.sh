#!/bin/bash
# Builds the libFuzzer targets (clang, ASan+UBSan), replays the saved findings in
# fuzz/regressions/, then fuzzes each target for SECONDS (default 60) from a corpus seeded
# with the repository's experiment, sweep and reference files. Fails on any crash, leak,
# sanitizer report, timeout (> 10 s per input) or out-of-memory (> 2 GB).
#   scripts/fuzz.sh [-b BUILD_DIR] [-t SECONDS] [TARGET...]
#   targets: config sweep evolve override time_spec reference_csv recording (default: all)
# A longer run (docs/robustness.md): scripts/fuzz.sh -t 3600; the corpus in
# BUILD_DIR/fuzz-corpus/ grows across runs. A finding is written to
# BUILD_DIR/fuzz-artifacts/TARGET/; fix it, then copy it to fuzz/regressions/TARGET/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
seconds=60
while getopts "b:t:" option; do
  case $option in
    b) build=$(realpath -m "$OPTARG") ;;
    t) seconds=$OPTARG ;;
    *) echo "usage: $0 [-b BUILD_DIR] [-t SECONDS] [TARGET...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config sweep evolve override time_spec reference_csv recording)
compiler=$(command -v clang++ || command -v clang++-14) ||
  { echo "fuzz: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSF_FUZZ=ON \
    -DCMAKE_CXX_COMPILER="$compiler" -DSF_BUILD_TESTS=OFF -DSF_BUILD_BENCH=OFF > /dev/null
fi
cmake --build "$build" -j "${JOBS:-2}" --target sf_fuzz

# seed TARGET: copies the target's seed files into its corpus (kept across runs).
seed() {
  local dir=$build/fuzz-corpus/$1
  mkdir -p "$dir"
  case $1 in
    config) cp "$root"/experiments/*/*.toml "$root"/tests/bad_inputs/exp/*.toml "$dir/" ;;
    sweep) cp "$root"/experiments/*/*.toml "$root"/tests/bad_inputs/sweep/*.toml "$dir/" ;;
    evolve) cp "$root"/experiments/*/*.toml "$root"/tests/bad_inputs/evolve/*.toml "$dir/" ;;
    override)  # the --set values of the bad-input corpus, one per line, plus valid ones
      grep -oE -- "--set [^ |]+" "$root/tests/bad_inputs/cases.txt" | sed 's/^--set //' \
        > "$dir/from_cases"
      printf 'swarm.robots=16\narena.size_m=10\nswarm.algorithm=arpc\n' > "$dir/valid"
      printf 'resources.distribution=clustered\nresources.cluster_side=3\n' > "$dir/clustered" ;;
    time_spec)
      for spec in 90s 0.25m,1.25m,30s 2.75min 1.5h " 10 sec , 2 m" 0s; do
        printf '%s' "$spec" > "$dir/$(printf '%s' "$spec" | md5sum | cut -c1-8)"
      done ;;
    reference_csv) cp "$root"/tests/bad_inputs/csv/*.csv "$dir/"
      cp "$root"/../shared/data/*.csv "$dir/" 2> /dev/null || true ;;
    recording) "$build/fuzz/sf_fuzz_seeds" "$dir" 2> /dev/null ;;
  esac
}

# Replays fuzz/regressions/TARGET/* (earlier findings) through TARGET; fails if one crashes.
replay_regressions() {
  local dir=$root/fuzz/regressions/$1
  [ -d "$dir" ] && [ -n "$(ls -A "$dir")" ] || return 0
  "$build/fuzz/sf_fuzz_$1" -runs=1 "$dir"/* > "$build/fuzz-logs/$1.regressions.log" 2>&1 ||
    { tail -30 "$build/fuzz-logs/$1.regressions.log"; echo "fuzz: $1: a saved regression crashes"; return 1; }
  echo "fuzz: $1: $(ls "$dir" | wc -l) saved regression inputs pass"
}

mkdir -p "$build/fuzz-logs"
status=0
summary=()
for target in "${targets[@]}"; do
  [ -x "$build/fuzz/sf_fuzz_$target" ] || { echo "fuzz: no target '$target'" >&2; exit 2; }
  seed "$target"
  replay_regressions "$target" || { status=1; continue; }
  artifacts=$build/fuzz-artifacts/$target/
  mkdir -p "$artifacts"
  dict=()
  [[ $target == config || $target == sweep || $target == evolve ]] && dict=(-dict="$root/fuzz/toml.dict")
  log=$build/fuzz-logs/$target.log
  if "$build/fuzz/sf_fuzz_$target" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$build/fuzz-corpus/$target" > "$log" 2>&1; then
    execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$')
    summary+=("$target: ${execs:-?} executions in ${seconds} s, no finding")
  else
    status=1
    grep -E 'ERROR|SUMMARY|Test unit written|==[0-9]+==|ParseDictionary' "$log" | head -10 || true
    summary+=("$target: FINDING, see $log and $artifacts")
  fi
done
printf 'fuzz: %s\n' "${summary[@]}"
exit $status
