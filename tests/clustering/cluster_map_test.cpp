// Algorithm 1 step by step on hand-made point sets (eps = 0.75 + 0.001 = 0.751 m, slack = eps).
#include "clustering/cluster_map.h"

#include <gtest/gtest.h>

#include <vector>

namespace sf {
namespace {

void update_with(ClusterMap& map, const std::vector<Vec2>& points) {
  map.add_points(points);
  map.update();
}

TEST(ClusterMap, NewPointsBecomeDbscanClustersAndSingletons) {
  ClusterMap map;
  map.add_points(std::vector<Vec2>{{10, 10}, {10.5, 10}, {11, 10}, {20, 20}});
  EXPECT_EQ(map.pending().size(), 4u);
  const UpdateStats s = map.update();
  EXPECT_TRUE(map.pending().empty());
  EXPECT_EQ(s.new_points, 4u);
  EXPECT_EQ(s.dbscan_clusters, 1u);
  EXPECT_EQ(s.singletons_memoised, 1u);
  ASSERT_EQ(map.clusters().size(), 1u);
  const Cluster& c = map.clusters()[0];
  EXPECT_EQ(c.id, 0u);
  EXPECT_NEAR(c.center.x, 10.5, 1e-12);  // centroid of the chain
  EXPECT_NEAR(c.center.y, 10.0, 1e-12);
  EXPECT_NEAR(c.radius_m, 0.5, 1e-12);  // max member distance
  EXPECT_EQ(c.visits, 3u);
  EXPECT_EQ(c.members.size(), 3u);
  EXPECT_EQ(map.singletons(), (std::vector<Vec2>{{20, 20}}));
}

TEST(ClusterMap, Step1AbsorbsPointsIntoExistingCluster) {
  ClusterMap map;
  update_with(map, {{0, 0}, {0.5, 0}});  // cluster: centre (0.25, 0), radius 0.25, 2 visits
  // (0.4, 0.1) is 0.180 m from the centre: absorbed. (0.25, 0.3) is 0.3 m away: not absorbed,
  // even though the refitted circle (centre (0.3, 0.0333), radius 0.3018) would contain it:
  // step 1 tests the circles as they stood when the update began.
  map.add_points(std::vector<Vec2>{{0.4, 0.1}, {0.25, 0.3}});
  UpdateStats s = map.update();
  EXPECT_EQ(s.points_absorbed, 1u);
  ASSERT_EQ(map.clusters().size(), 1u);
  const Cluster& c = map.clusters()[0];
  EXPECT_EQ(c.visits, 3u);
  EXPECT_EQ(c.members.size(), 3u);
  EXPECT_NEAR(c.center.x, 0.3, 1e-12);
  EXPECT_NEAR(c.center.y, 0.1 / 3.0, 1e-12);
  EXPECT_NEAR(c.radius_m, std::hypot(0.3, 0.1 / 3.0), 1e-12);  // member (0,0) is farthest
  EXPECT_EQ(map.singletons(), (std::vector<Vec2>{{0.25, 0.3}}));
  // Next update: a new point inside grows nothing; the stored singleton is now inside the
  // circle and is absorbed in step 1 too.
  map.add_points(std::vector<Vec2>{{0.3, 0.05}});
  s = map.update();
  EXPECT_EQ(s.points_absorbed, 1u);
  EXPECT_EQ(s.singletons_absorbed, 1u);
  EXPECT_TRUE(map.singletons().empty());
  EXPECT_EQ(map.clusters()[0].visits, 5u);
}

TEST(ClusterMap, Step1RadiusNeverShrinks) {
  ClusterMap map;
  update_with(map, {{0, 0}, {1, 0}});  // 1 m apart > eps: two singletons
  ASSERT_EQ(map.clusters().size(), 0u);
  const std::uint64_t id = map.add_cluster({{0, 0}, 2.0}, 1);  // forced cluster, member (0,0)
  EXPECT_EQ(id, 0u);
  update_with(map, {{0.1, 0}});
  // The new point and both singletons lie inside the forced circle and are absorbed. Members
  // (0,0) (the forced centre), (0.1,0), (0,0), (1,0): centroid (0.275, 0), farthest member
  // 0.725 m, but the radius stays at its start-of-update value 2.
  ASSERT_EQ(map.clusters().size(), 1u);
  EXPECT_EQ(map.clusters()[0].visits, 4u);
  EXPECT_NEAR(map.clusters()[0].center.x, 0.275, 1e-12);
  EXPECT_EQ(map.clusters()[0].radius_m, 2.0);
  EXPECT_TRUE(map.singletons().empty());
}

TEST(ClusterMap, Step3aPairsNoiseWithSingletonWithinEpsOnly) {
  ClusterMap map;
  update_with(map, {{5, 5}});
  ASSERT_EQ(map.singletons().size(), 1u);
  // 0.76 m > eps: the new point is memoised beside the old one.
  map.add_points(std::vector<Vec2>{{5.76, 5}});
  UpdateStats s = map.update();
  EXPECT_EQ(s.pair_clusters, 0u);
  EXPECT_EQ(map.singletons().size(), 2u);
  EXPECT_TRUE(map.clusters().empty());
  // (4.3, 5) is 0.7 m <= eps from (5, 5) and 1.46 m from (5.76, 5): pairs with (5, 5).
  map.add_points(std::vector<Vec2>{{4.3, 5}});
  s = map.update();
  EXPECT_EQ(s.pair_clusters, 1u);
  EXPECT_EQ(s.clusters_added, 1u);
  ASSERT_EQ(map.clusters().size(), 1u);
  const Cluster& c = map.clusters()[0];
  EXPECT_NEAR(c.center.x, 4.65, 1e-12);
  EXPECT_NEAR(c.radius_m, 0.35, 1e-12);
  EXPECT_EQ(c.visits, 2u);
  EXPECT_EQ(map.singletons(), (std::vector<Vec2>{{5.76, 5}}));
}

TEST(ClusterMap, Step3aPairsWithOldestOfSeveralSingletons) {
  ClusterMap map;
  update_with(map, {{0, 0}});
  update_with(map, {{1.2, 0}});
  // (0.6, 0) is 0.6 m from both: the older singleton (0, 0) is taken.
  update_with(map, {{0.6, 0}});
  ASSERT_EQ(map.clusters().size(), 1u);
  EXPECT_NEAR(map.clusters()[0].center.x, 0.3, 1e-12);
  EXPECT_EQ(map.singletons(), (std::vector<Vec2>{{1.2, 0}}));
}

TEST(ClusterMap, Step3bNewClusterAbsorbsSingletonsWithinRadiusPlusSlack) {
  ClusterMap map;
  update_with(map, {{30, 30}, {30, 28.6}});  // two singletons, 1.4 m apart
  ASSERT_EQ(map.singletons().size(), 2u);
  // Chain at y = 30.6 (0.5 m steps): DBSCAN cluster, centre (30, 30.6), radius 0.5. Singleton
  // (30, 30) is 0.6 m from the centre <= 0.5 + 0.751: absorbed (it is never paired in 3a,
  // which only handles noise points). (30, 28.6) is 2.0 m away > 1.251: stays.
  map.add_points(std::vector<Vec2>{{29.5, 30.6}, {30, 30.6}, {30.5, 30.6}});
  const UpdateStats s = map.update();
  EXPECT_EQ(s.singletons_absorbed, 1u);
  ASSERT_EQ(map.clusters().size(), 1u);
  const Cluster& c = map.clusters()[0];
  EXPECT_EQ(c.visits, 4u);
  EXPECT_NEAR(c.center.x, 30.0, 1e-12);
  EXPECT_NEAR(c.center.y, 30.45, 1e-12);                  // centroid of the 4 members
  EXPECT_NEAR(c.radius_m, std::hypot(0.5, 0.15), 1e-12);  // end members of the chain
  EXPECT_EQ(map.singletons(), (std::vector<Vec2>{{30, 28.6}}));
}

// Equation 1 on one pair. Existing cluster A: chain (-1,0)..(1,0) at 0.5 m steps, centre
// (0,0), r1 = 1, v1 = 5. New cluster B: (0.9, 0.5) and (0.9, 1.0) (both > 1 m from A's
// centre, so not absorbed in step 1): centre (0.9, 0.75), r2 = 0.25, v2 = 2.
// d = |(0.9, 0.75)| = 1.171537 < r1 + r2 = 1.25: they overlap.
// Lens area (computed independently) = 0.0179362; union U = pi + pi/16 - lens = 3.320006 m^2.
// Eq. 1 holds iff U < tau * alpha * (v1 + v2) = tau * 0.75 * 7, i.e. tau > 0.6323821.
// Merged: centre = (5 * (0,0) + 2 * (0.9, 0.75)) / 7 = (0.257143, 0.214286);
// radius = max(|c - cA| + 1, |c - cB| + 0.25) = max(1.334725, 1.086806) = 1.334725.
ClusterMap overlap_scenario(const ClusterMapParams& params, UpdateStats* stats) {
  ClusterMap map(params);
  update_with(map, {{-1, 0}, {-0.5, 0}, {0, 0}, {0.5, 0}, {1, 0}});
  map.add_points(std::vector<Vec2>{{0.9, 0.5}, {0.9, 1.0}});
  *stats = map.update();
  return map;
}

TEST(ClusterMap, Equation1AcceptsMerge) {
  for (const double tau : {0.98, 0.6324}) {
    ClusterMapParams p;
    p.tau = tau;
    UpdateStats s;
    const ClusterMap map = overlap_scenario(p, &s);
    EXPECT_EQ(s.merges_accepted, 1u) << "tau " << tau;
    EXPECT_EQ(s.merges_refused, 0u);
    ASSERT_EQ(map.clusters().size(), 1u);
    const Cluster& c = map.clusters()[0];
    EXPECT_EQ(c.id, 0u);  // the existing cluster keeps its id
    EXPECT_EQ(c.visits, 7u);
    EXPECT_EQ(c.members.size(), 7u);
    EXPECT_NEAR(c.center.x, 1.8 / 7.0, 1e-12);
    EXPECT_NEAR(c.center.y, 1.5 / 7.0, 1e-12);
    EXPECT_NEAR(c.radius_m, 1.3347249861, 1e-9);
  }
}

TEST(ClusterMap, Equation1RefusesMerge) {
  for (const double tau : {0.6323, 0.3}) {
    ClusterMapParams p;
    p.tau = tau;
    UpdateStats s;
    const ClusterMap map = overlap_scenario(p, &s);
    EXPECT_EQ(s.merges_accepted, 0u) << "tau " << tau;
    EXPECT_EQ(s.merges_refused, 1u);
    ASSERT_EQ(map.clusters().size(), 2u);  // B is added as its own cluster
    EXPECT_EQ(map.clusters()[0].radius_m, 1.0);
    EXPECT_NEAR(map.clusters()[1].center.y, 0.75, 1e-12);
    EXPECT_EQ(map.clusters()[1].id, 1u);
  }
}

// Authors' rule on the same pair: U * pi R^2 / (pi R^2 + 7 * pi * 0.16) with R = 1.334725:
// 3.320006 * 5.59666 / (5.59666 + 3.51858) = 2.038456. Refused at tau 0.98, accepted at 2.1.
TEST(ClusterMap, AuthorsMergeRule) {
  ClusterMapParams p;
  p.merge_rule = MergeRule::kAuthorsCode;
  UpdateStats s;
  p.tau = 0.98;
  EXPECT_EQ(overlap_scenario(p, &s).clusters().size(), 2u);
  EXPECT_EQ(s.merges_refused, 1u);
  p.tau = 2.04;
  EXPECT_EQ(overlap_scenario(p, &s).clusters().size(), 1u);
  p.tau = 2.038;
  EXPECT_EQ(overlap_scenario(p, &s).clusters().size(), 2u);
}

TEST(ClusterMap, AuthorsOverlapRuleUsesCentreInsideRadiusPlusQuarterSlack) {
  // Same pair: d = 1.1715 <= r1 + s/4 = 1 + 0.751/4 = 1.18775, so B's centre is inside A's
  // radius + s/4 and the pair counts as overlapping (Eq. 1 then accepts at tau 0.98).
  ClusterMapParams p;
  p.overlap_rule = OverlapRule::kCentreInsideSlack;
  UpdateStats s;
  EXPECT_EQ(overlap_scenario(p, &s).clusters().size(), 1u);
  p.growth_slack_m = 0.6;  // 1 + 0.15 = 1.15 < 1.1715 and 0.25 + 0.15 < d: no overlap
  EXPECT_EQ(overlap_scenario(p, &s).clusters().size(), 2u);
  EXPECT_EQ(s.merges_refused + s.merges_accepted, 0u);
}

TEST(ClusterMap, AbsorbWithinSlackOption) {
  ClusterMapParams p;
  p.absorb_within_slack = true;  // step 1 reach = radius + 0.751
  ClusterMap with_slack(p);
  ClusterMap plain;
  for (ClusterMap* m : {&with_slack, &plain}) {
    update_with(*m, {{0, 0}, {0.5, 0}});  // centre (0.25, 0), radius 0.25
    update_with(*m, {{1.0, 0}});          // 0.75 m from the centre
  }
  EXPECT_EQ(with_slack.clusters()[0].visits, 3u);
  EXPECT_TRUE(with_slack.singletons().empty());
  EXPECT_EQ(plain.clusters()[0].visits, 2u);
  EXPECT_EQ(plain.singletons().size(), 1u);
}

TEST(ClusterMap, EmptyUpdateDoesNothing) {
  ClusterMap map;
  update_with(map, {{0, 0}, {0.5, 0}, {3, 3}});
  const std::vector<Cluster> before = map.clusters();
  const UpdateStats s = map.update();
  EXPECT_EQ(s.new_points, 0u);
  EXPECT_EQ(map.clusters(), before);
  EXPECT_EQ(s.cluster_count, 1u);
  EXPECT_EQ(s.singleton_count, 1u);
}

TEST(ClusterMap, InsideAnyAndErase) {
  ClusterMap map;
  update_with(map, {{0, 0}, {0.5, 0}});
  map.add_cluster({{10, 10}, 1.0}, 1);
  EXPECT_TRUE(map.inside_any({0.25, 0.25}));  // on the circle: inclusive
  EXPECT_TRUE(map.inside_any({10.5, 10.5}));
  EXPECT_FALSE(map.inside_any({0.25, 0.26}));
  EXPECT_FALSE(map.inside_any({5, 5}));
  map.erase_cluster(0);
  EXPECT_FALSE(map.inside_any({0.25, 0}));
  EXPECT_TRUE(map.inside_any({10, 10}));
  EXPECT_EQ(map.clusters()[0].id, 1u);
}

}  // namespace
}  // namespace sf
