// ARPC's nest: the map update period, the repulsion-target choice (never inside a cluster;
// fallbacks when the map is empty or covered), and the authors'-code missions: forced clusters
// at failed targets, timeouts, the stale-mission cluster at the nest.
#include "controllers/arpc/arpc_nest.h"

#include <gtest/gtest.h>

#include <vector>

#include "controllers/arpc/arpc_controller.h"
#include "core/rng.h"
#include "from_config.h"
#include "sim/sim_config.h"

namespace sf {
namespace {

SimConfig config_for(ArpcVariant variant, std::int64_t seed = 1) {
  SimConfig c;
  c.swarm.robots = 4;
  c.run.seed = seed;
  c.params<ArpcParams>().variant = variant;
  return c;
}

/// Robot 3 reports (the tests never give it a mission).
void report(ArpcNest& nest, const std::vector<Vec2>& points, TripReport r = {}) {
  nest.report_trip(3, points, {}, r);
}

/// Pairs of points 0.4 m apart at random places, over `updates` map updates.
void fill_map(ArpcNest& nest, std::uint64_t seed, int pairs_per_update, int updates) {
  Rng rng(seed);
  for (int u = 1; u <= updates; ++u) {
    std::vector<Vec2> pts;
    for (int i = 0; i < pairs_per_update; ++i) {
      const Vec2 p{rng.uniform(-6.5, 6.5), rng.uniform(-6.5, 6.5)};
      pts.push_back(p);
      pts.push_back(p + Vec2::from_polar(0.4, rng.uniform(0.0, 6.28)));
    }
    report(nest, pts);
    nest.post_step({80 * u, 5.0 * u, 16});
  }
}

/// Points 0.3 m apart (< both variants' eps) over [-7.2, 7.2]^2: DBSCAN makes one cluster,
/// centred at the origin with radius 7.2 sqrt 2, covering the forage square.
std::vector<Vec2> covering_grid() {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 48; ++i)
    for (int j = 0; j <= 48; ++j) pts.push_back({-7.2 + 0.3 * i, -7.2 + 0.3 * j});
  return pts;
}

TEST(ArpcNest, MapUpdatesOnlyOnUpdatePeriodTicks) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kPaper));
  report(nest, {{1, 1}, {1.5, 1}});
  for (std::int64_t tick = 1; tick < 80; ++tick) nest.post_step({tick, tick / 16.0, 16});
  EXPECT_TRUE(nest.map().clusters().empty());
  EXPECT_EQ(nest.map().pending().size(), 2u);
  nest.post_step({80, 5.0, 16});
  EXPECT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_TRUE(nest.map().pending().empty());
  EXPECT_EQ(nest.stats().map_updates, 1);
}

TEST(ArpcNest, CandidateSelectionNeverReturnsAPointInsideACluster) {
  for (std::int64_t seed = 1; seed <= 20; ++seed) {
    ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kPaper, seed));
    fill_map(nest, static_cast<std::uint64_t>(seed), 20, 4);
    ASSERT_GT(nest.map().clusters().size(), 10u);
    int chosen = 0;
    for (int i = 0; i < 200; ++i) {
      const auto target = nest.choose_repulsion_target(0, 10.0);
      if (!target) continue;
      ++chosen;
      for (const Cluster& c : nest.map().clusters())
        ASSERT_GT(distance(*target, c.center), c.radius_m) << "seed " << seed;
      EXPECT_LE(std::max(std::abs(target->x), std::abs(target->y)), 6.915);
    }
    EXPECT_GT(chosen, 0) << "seed " << seed;
  }
}

TEST(ArpcNest, PaperVariantFallsBackToUninformedOnAnEmptyOrCoveredMap) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kPaper));
  EXPECT_FALSE(nest.choose_repulsion_target(0, 1.0).has_value());
  EXPECT_EQ(nest.stats().empty_map_fallbacks, 1);
  report(nest, covering_grid());
  nest.post_step({80, 5.0, 16});
  ASSERT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_FALSE(nest.choose_repulsion_target(0, 6.0).has_value());
  EXPECT_EQ(nest.stats().no_free_fallbacks, 1);
  EXPECT_EQ(nest.map().clusters().size(), 1u);  // nothing deleted
}

TEST(ArpcNest, AuthorsVariantTargetsAnEmptyMapAndDeletesTheWorstClusterWhenCovered) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kAuthorsCode));
  EXPECT_TRUE(nest.choose_repulsion_target(0, 1.0).has_value());
  report(nest, covering_grid());
  nest.post_step({80, 5.0, 16});
  ASSERT_EQ(nest.map().clusters().size(), 1u);
  const auto target = nest.choose_repulsion_target(1, 6.0);
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(nest.stats().clusters_deleted, 1);
  EXPECT_TRUE(nest.map().clusters().empty());
}

TEST(ArpcNest, ForcedClusterMarksAFailedTargetButNotASuccessfulOne) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kAuthorsCode));
  const Vec2 a = *nest.choose_repulsion_target(0, 200.0);
  ASSERT_TRUE(nest.choose_repulsion_target(1, 200.0).has_value());
  TripReport failed;
  failed.repulsion_trip = true;
  nest.report_trip(0, {}, {}, failed);
  ASSERT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_EQ(nest.map().clusters()[0].center, a);
  EXPECT_NEAR(nest.map().clusters()[0].radius_m, 0.98, 1e-12);  // tau
  EXPECT_EQ(nest.map().clusters()[0].visits, 1u);
  TripReport found = failed;
  found.found_food = true;
  nest.report_trip(1, {}, {}, found);
  EXPECT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_EQ(nest.stats().repulsion_resolved, 2);
  EXPECT_EQ(nest.stats().repulsion_found, 1);
}

TEST(ArpcNest, ExhaustedSpiralIsReportedFromTheFieldOnce) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kAuthorsCode));
  const Vec2 a = *nest.choose_repulsion_target(2, 200.0);
  nest.report_spiral_exhausted(2);
  ASSERT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_EQ(nest.map().clusters()[0].center, a);
  nest.report_trip(2, {}, {}, TripReport{});  // returns empty-handed: already resolved
  EXPECT_EQ(nest.map().clusters().size(), 1u);
}

TEST(ArpcNest, PaperVariantAddsNoForcedClusters) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kPaper));
  report(nest, {{5, 5}, {5.5, 5}});
  nest.post_step({80, 5.0, 16});
  ASSERT_TRUE(nest.choose_repulsion_target(0, 10.0).has_value());
  nest.report_spiral_exhausted(0);
  nest.report_trip(0, {}, {}, TripReport{});
  EXPECT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_EQ(nest.stats().forced_clusters, 0);
}

TEST(ArpcNest, TimedOutMissionGetsAForcedClusterAndItsStaleResolutionOneAtTheNest) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kAuthorsCode));
  const Vec2 a = *nest.choose_repulsion_target(0, 100.0);
  nest.post_step({16 * 699 + 1, 699.0625, 16});
  EXPECT_TRUE(nest.map().clusters().empty());
  nest.post_step({16 * 700 + 1, 700.0625, 16});  // 600 s after dispatch
  ASSERT_EQ(nest.map().clusters().size(), 1u);
  EXPECT_EQ(nest.map().clusters()[0].center, a);
  EXPECT_EQ(nest.stats().missions_timed_out, 1);
  TripReport found;
  found.found_food = true;
  nest.report_trip(0, {}, {}, found);  // the authors' default entry: a cluster at (0, 0)
  ASSERT_EQ(nest.map().clusters().size(), 2u);
  EXPECT_EQ(nest.map().clusters()[1].center, Vec2(0, 0));
  SimConfig c = config_for(ArpcVariant::kAuthorsCode);
  c.params<ArpcParams>().stale_mission_cluster = ArpcSwitch::kOff;
  ArpcNest fixed = test::nest_for<ArpcController>(c);
  fixed.choose_repulsion_target(0, 100.0);
  fixed.post_step({16 * 700 + 1, 700.0625, 16});
  fixed.report_trip(0, {}, {}, found);
  EXPECT_EQ(fixed.map().clusters().size(), 1u);
}

TEST(ArpcNest, LayersCarryClustersTheirMembersAndSingletons) {
  ArpcNest nest = test::nest_for<ArpcController>(config_for(ArpcVariant::kPaper));
  report(nest, {{1, 1}, {1.5, 1}, {5, 5}});
  nest.post_step({80, 5.0, 16});
  Layers layers(kArpcLayers.size());
  nest.fill_layers(layers);
  const auto& circles = layers[kArpcClusters].circles;
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_EQ(layers[kArpcMembers].points.size(), 2u);
  EXPECT_EQ(circles[0].count, 2);  // visits
  EXPECT_NEAR(circles[0].radius_m, 0.25, 1e-12);
  ASSERT_EQ(layers[kArpcSingletons].points.size(), 1u);
  EXPECT_EQ(layers[kArpcSingletons].points[0].position, Vec2(5, 5));
  std::vector<std::pair<std::string, double>> extras;
  nest.append_extras(extras);
  auto value = [&](const std::string& key) {
    for (const auto& [k, v] : extras)
      if (k == key) return v;
    return -1.0;
  };
  EXPECT_EQ(value("arpc_clusters"), 1.0);
  EXPECT_EQ(value("arpc_points_reported"), 3.0);
  EXPECT_EQ(value("arpc_map_updates"), 1.0);
}

}  // namespace
}  // namespace sf
