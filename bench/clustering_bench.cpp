// DBSCAN and the ARPC cluster map update at 10^2, 10^3, 10^4 new points. Points come as robot
// trips (random walks of 20 points, steps 0.3-0.9 m) started uniformly in a square of side
// sqrt(n) m, so density is about one point per m^2 at every size. The steady-state update()
// benchmarks start from a map warmed by 10 earlier updates of n points each.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "clustering/cluster_map.h"
#include "clustering/dbscan.h"
#include "core/angle.h"
#include "core/rng.h"

namespace sf {
namespace {

constexpr int kPointsPerTrip = 20;
constexpr int kWarmUpdates = 10;

std::vector<Vec2> trips(std::size_t n, std::uint64_t seed) {
  const double side = std::sqrt(static_cast<double>(n));
  Rng rng(seed);
  std::vector<Vec2> out;
  out.reserve(n);
  while (out.size() < n) {
    Vec2 p{rng.uniform(0, side), rng.uniform(0, side)};
    for (int k = 0; k < kPointsPerTrip && out.size() < n; ++k) {
      out.push_back(p);
      p += Vec2::from_polar(rng.uniform(0.3, 0.9), rng.uniform(0, kTwoPi));
    }
  }
  return out;
}

void BM_Dbscan(benchmark::State& state) {
  const std::vector<Vec2> pts = trips(static_cast<std::size_t>(state.range(0)), 1);
  DbscanWorkspace ws;
  DbscanResult out;
  for (auto _ : state) {
    dbscan(pts, {0.751, 2}, out, ws);
    benchmark::DoNotOptimize(out.cluster_count);
  }
  state.counters["clusters"] = out.cluster_count;
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Dbscan)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

ClusterMap warmed_map(std::size_t n, const ClusterMapParams& params) {
  ClusterMap map(params);
  for (int u = 0; u < kWarmUpdates; ++u) {
    map.add_points(trips(n, 100 + u));
    map.update();
  }
  return map;
}

/// Each iteration feeds one of kBatches pre-made batches of n points into the same map, so
/// the timed cost includes the amortised growth of member vectors, as in a long run. The
/// iteration count is fixed to one simulated hour of 5 s updates, so the map's history (and
/// memory) stays what a real run would have.
constexpr int kBatches = 8;
constexpr int kUpdatesPerSimHour = 720;

void run_update_bench(benchmark::State& state, const ClusterMapParams& params) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ClusterMap map = warmed_map(n, params);
  std::vector<std::vector<Vec2>> batches;
  for (int b = 0; b < kBatches; ++b) batches.push_back(trips(n, 1000 + b));
  UpdateStats stats;
  std::size_t next = 0;
  for (auto _ : state) {
    map.add_points(batches[next++ % kBatches]);
    stats = map.update();
    benchmark::DoNotOptimize(stats);
  }
  state.counters["clusters"] = static_cast<double>(map.clusters().size());
  state.counters["singletons"] = static_cast<double>(map.singletons().size());
  state.counters["absorbed"] = stats.points_absorbed;
  state.counters["merges"] = stats.merges_accepted;
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

/// First update on an empty map: all the work is DBSCAN, pairing and step 3b merges.
void BM_ClusterMapUpdateCold(benchmark::State& state) {
  const std::vector<Vec2> fresh = trips(static_cast<std::size_t>(state.range(0)), 7);
  UpdateStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    ClusterMap map;
    state.ResumeTiming();
    map.add_points(fresh);
    stats = map.update();
    benchmark::DoNotOptimize(stats);
  }
  state.counters["new_clusters"] = stats.dbscan_clusters;
  state.counters["merges"] = stats.merges_accepted;
  state.counters["refused"] = stats.merges_refused;
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ClusterMapUpdateCold)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

/// Steady state: most new points fall into existing clusters (step 1).
void BM_ClusterMapUpdate(benchmark::State& state) { run_update_bench(state, {}); }
BENCHMARK(BM_ClusterMapUpdate)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Iterations(kUpdatesPerSimHour)
    ->Unit(benchmark::kMicrosecond);

void BM_ClusterMapUpdateAuthorsRule(benchmark::State& state) {
  ClusterMapParams p;
  p.merge_rule = MergeRule::kAuthorsCode;
  p.overlap_rule = OverlapRule::kCentreInsideSlack;
  p.absorb_within_slack = true;
  run_update_bench(state, p);
}
BENCHMARK(BM_ClusterMapUpdateAuthorsRule)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Iterations(kUpdatesPerSimHour)
    ->Unit(benchmark::kMicrosecond);

std::vector<Vec2> candidate_targets(std::size_t n) {
  const double side = std::sqrt(static_cast<double>(n));
  std::vector<Vec2> queries(1000);
  Rng rng(3);
  for (Vec2& q : queries) q = {rng.uniform(0, side), rng.uniform(0, side)};
  return queries;
}

/// 1000 repulsion-target candidates against a warmed map (one robot's departure, worst case).
void BM_InsideAny1000(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ClusterMap map = warmed_map(n, {});
  const std::vector<Vec2> queries = candidate_targets(n);
  for (auto _ : state) {
    int inside = 0;
    for (const Vec2 q : queries) inside += map.inside_any(q);
    benchmark::DoNotOptimize(inside);
  }
  state.counters["clusters"] = static_cast<double>(map.clusters().size());
}
BENCHMARK(BM_InsideAny1000)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

/// The same queries by a linear scan over the clusters, for comparison with the index.
void BM_InsideAnyLinearScan1000(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ClusterMap map = warmed_map(n, {});
  const std::vector<Vec2> queries = candidate_targets(n);
  for (auto _ : state) {
    int inside = 0;
    for (const Vec2 q : queries) {
      for (const Cluster& c : map.clusters()) {
        if (disc_contains(c.circle(), q)) {
          ++inside;
          break;
        }
      }
    }
    benchmark::DoNotOptimize(inside);
  }
}
BENCHMARK(BM_InsideAnyLinearScan1000)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sf
