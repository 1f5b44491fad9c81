// Uniform grid: rebuild and per-point radius queries at robot-swarm sizes. Points are uniform
// in a square of side 2 * sqrt(n) m (0.25 robots per m^2), cell 1 m, query radius 0.5 m.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "spatial/uniform_grid.h"

namespace sf {
namespace {

constexpr double kCellM = 1.0;
constexpr double kQueryRadiusM = 0.5;

struct Swarm {
  std::vector<Vec2> points;
  GridBounds bounds;
};

Swarm make_swarm(std::size_t n) {
  const double side = 2.0 * std::sqrt(static_cast<double>(n));
  Rng rng(n);
  Swarm s{std::vector<Vec2>(n), {{0, 0}, {side, side}}};
  for (Vec2& p : s.points) p = {rng.uniform(0, side), rng.uniform(0, side)};
  return s;
}

void BM_GridRebuild(benchmark::State& state) {
  const Swarm s = make_swarm(static_cast<std::size_t>(state.range(0)));
  UniformGrid grid;
  for (auto _ : state) {
    grid.rebuild(s.points, kCellM, s.bounds);
    benchmark::DoNotOptimize(grid.live_count());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GridRebuild)->Arg(16)->Arg(256)->Arg(4096);

void BM_GridQueryEveryPoint(benchmark::State& state) {
  const Swarm s = make_swarm(static_cast<std::size_t>(state.range(0)));
  UniformGrid grid;
  grid.rebuild(s.points, kCellM, s.bounds);
  for (auto _ : state) {
    std::size_t found = 0;
    for (const Vec2 p : s.points) {
      grid.for_each_within(p, kQueryRadiusM, [&](std::uint32_t) { ++found; });
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GridQueryEveryPoint)->Arg(16)->Arg(256)->Arg(4096);

/// One simulator tick's worth: rebuild the robot grid, then one query per robot.
void BM_GridRebuildAndQuery(benchmark::State& state) {
  const Swarm s = make_swarm(static_cast<std::size_t>(state.range(0)));
  UniformGrid grid;
  for (auto _ : state) {
    grid.rebuild(s.points, kCellM, s.bounds);
    std::size_t found = 0;
    for (const Vec2 p : s.points) {
      grid.for_each_within(p, kQueryRadiusM, [&](std::uint32_t) { ++found; });
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GridRebuildAndQuery)->Arg(16)->Arg(256)->Arg(4096);

/// Brute force for scale: every point against every point.
void BM_BruteForceQuery(benchmark::State& state) {
  const Swarm s = make_swarm(static_cast<std::size_t>(state.range(0)));
  const double r_sq = kQueryRadiusM * kQueryRadiusM;
  for (auto _ : state) {
    std::size_t found = 0;
    for (const Vec2 p : s.points) {
      for (const Vec2 q : s.points) found += distance_sq(p, q) <= r_sq;
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BruteForceQuery)->Arg(16)->Arg(256)->Arg(4096);

}  // namespace
}  // namespace sf
