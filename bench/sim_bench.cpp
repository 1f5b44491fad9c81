// Simulator throughput: robot-ticks per second at several swarm sizes, and whole paper-setup
// runs. Run: build/sf_bench --benchmark_filter=Sim
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/simulation.h"

namespace sf {
namespace {

/// Fixed-length runs (no resources collected early) with arena area growing with the swarm,
/// so density stays near the paper's 16 robots on 14 x 14 m.
void BM_SimRobotTicks(benchmark::State& state) {
  const auto robots = state.range(0);
  SimConfig c;
  c.swarm.robots = robots;
  c.swarm.placement = robots <= 16 ? Placement::kPaperGrid : Placement::kRandom;
  c.arena.size_m = 14.0 * std::sqrt(static_cast<double>(robots) / 16.0);
  c.resources.count = 48 * robots / 16;
  c.run.max_time_s = robots >= 4096 ? 20.0 : 200.0;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    const RunResult r = simulate(c);
    ticks += r.ticks;
    benchmark::DoNotOptimize(r.picked_up);
  }
  state.counters["robot_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks * robots), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimRobotTicks)->Arg(16)->Arg(256)->Arg(4096)->Unit(benchmark::kMillisecond);

/// One whole paper-setup run (14 x 14 m, 16 robots, 48 random, until all delivered) per
/// iteration, seeds 1..100, so the mean covers the spread of run lengths (their spread is
/// +-25 %: fewer seeds make the mean move with any change of trajectories).
/// sim_s_per_s (simulated seconds per CPU second) does not depend on the run lengths.
void BM_SimPaperRun(benchmark::State& state) {
  SimConfig c;
  c.swarm.algorithm = static_cast<int>(state.range(0));
  std::int64_t seed = 1;
  double sim_s = 0.0;
  for (auto _ : state) {
    c.run.seed = seed++;
    const RunResult r = simulate(c);
    sim_s += r.sim_time_s;
  }
  state.counters["sim_s_per_run"] =
      benchmark::Counter(sim_s / static_cast<double>(state.iterations()));
  state.counters["sim_s_per_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimPaperRun)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sf
