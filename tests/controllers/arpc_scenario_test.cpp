// Whole ARPC runs on tiny configurations: both variants collect every resource, results are a
// pure function of the seed, and the telemetry shows the mechanism at work.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "config/result_json.h"
#include "controllers/arpc/arpc_nest.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"

namespace sf {
namespace {

SimConfig small_arena(ArpcVariant variant, std::int64_t seed = 1) {
  SimConfig c;
  c.swarm.algorithm = algorithm_index("arpc");
  c.swarm.robots = 6;
  c.swarm.placement = Placement::kNest;
  c.arena.size_m = 5.0;
  c.resources.count = 12;
  c.run.max_time_s = 6000.0;
  c.run.seed = seed;
  c.params<ArpcParams>().variant = variant;
  return c;
}

std::map<std::string, double> extras_of(const RunResult& r) {
  return {r.extras.begin(), r.extras.end()};
}

class ArpcScenario : public ::testing::TestWithParam<ArpcVariant> {};

TEST_P(ArpcScenario, CollectsEveryResourceOfASmallArena) {
  for (std::int64_t seed = 1; seed <= 3; ++seed) {
    const RunResult r = simulate(small_arena(GetParam(), seed));
    EXPECT_EQ(r.collected, 12) << "seed " << seed;
    ASSERT_TRUE(r.completion_s.has_value());
    const auto x = extras_of(r);
    EXPECT_GT(x.at("arpc_points_reported"), 0.0);
    EXPECT_GT(x.at("arpc_map_updates"), 0.0);
    EXPECT_GT(x.at("arpc_max_clusters"), 0.0);
    EXPECT_GT(x.at("arpc_repulsion_trips"), 0.0) << "seed " << seed;
    EXPECT_LE(x.at("arpc_repulsion_found"), x.at("arpc_repulsion_resolved"));
    EXPECT_LE(x.at("arpc_repulsion_resolved"), x.at("arpc_repulsion_trips"));
  }
}

TEST_P(ArpcScenario, TelemetryCountsTripsByKindWithCpfasNames) {
  const RunResult r = simulate(small_arena(GetParam()));
  const auto x = extras_of(r);
  const double trips = x.at("site_fidelity_trips") + x.at("pheromone_trips") +
                       x.at("repulsion_trips") + x.at("random_trips");
  EXPECT_EQ(trips, x.at("arpc_reports"));  // one departure per return to the nest
  EXPECT_GT(x.at("random_trips"), 0.0);
  EXPECT_GT(x.at("site_fidelity_trips"), 0.0);
  EXPECT_EQ(x.at("repulsion_trips"), x.at("arpc_repulsion_trips"));
  EXPECT_DOUBLE_EQ(x.at("arpc_points_per_report"),
                   x.at("arpc_points_reported") / x.at("arpc_reports"));
  EXPECT_GT(x.at("arpc_lost_resource_events"), 0.0);
  EXPECT_GE(x.at("arpc_max_clusters"), x.at("arpc_clusters"));
  EXPECT_TRUE(x.contains("arpc_forced_clusters"));
  EXPECT_TRUE(x.contains("give_ups"));
  if (GetParam() == ArpcVariant::kPaper) {
    EXPECT_EQ(x.at("arpc_lost_trips"), 0.0);  // the flag does not survive the nest
  } else {
    EXPECT_GT(x.at("arpc_lost_trips"), 0.0);
  }
}

TEST_P(ArpcScenario, SameSeedGivesIdenticalResultsDifferentSeedsDiffer) {
  SimConfig c = small_arena(GetParam());
  const std::string a = run_result_json(c, simulate(c));
  EXPECT_EQ(run_result_json(c, simulate(c)), a);
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), a);
}

TEST_P(ArpcScenario, SnapshotsCarryTheMapAndTheRecordedPoints) {
  SimConfig c = small_arena(GetParam());
  c.run.max_time_s = 400.0;
  std::size_t max_clusters = 0, max_points = 0, samples = 0;
  RunHooks hooks;
  hooks.sample_every_ticks = 80;
  hooks.on_sample = [&](const Snapshot& s) {
    ++samples;
    ASSERT_EQ(s.layers.size(), kArpcLayers.size());
    max_clusters = std::max(max_clusters, s.layers[kArpcClusters].circles.size());
    max_points = std::max(max_points, s.layers[kArpcRepulsive].points.size());
    for (const auto& p : s.layers[kArpcRepulsive].points) EXPECT_LT(p.tag, 6);  // the robot
    for (const auto& robot : s.robots) EXPECT_LT(robot.state, 6);
  };
  simulate(c, &hooks);
  EXPECT_GT(samples, 10u);
  EXPECT_GT(max_clusters, 0u);
  EXPECT_GT(max_points, 0u);
}

INSTANTIATE_TEST_SUITE_P(Variants, ArpcScenario,
                         ::testing::Values(ArpcVariant::kPaper, ArpcVariant::kAuthorsCode),
                         [](const auto& info) {
                           return info.param == ArpcVariant::kPaper ? std::string("Paper")
                                                                    : std::string("AuthorsCode");
                         });

TEST(ArpcScenario, VariantsDiffer) {
  const RunResult paper = simulate(small_arena(ArpcVariant::kPaper));
  const RunResult authors = simulate(small_arena(ArpcVariant::kAuthorsCode));
  EXPECT_NE(paper.pickup_times_s(), authors.pickup_times_s());
  EXPECT_GT(extras_of(authors).at("arpc_forced_clusters"), 0.0);
  EXPECT_EQ(extras_of(paper).at("arpc_forced_clusters"), 0.0);
}

}  // namespace
}  // namespace sf
