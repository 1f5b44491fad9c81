// Properties of the cluster map over long random runs: determinism, invariants that follow
// from Algorithm 1, and the indexed inside_any() against a linear scan.
#include <gtest/gtest.h>

#include <vector>

#include "clustering/cluster_map.h"
#include "core/angle.h"
#include "core/rng.h"

namespace sf {
namespace {

/// Robots' trips as random walks with steps of about alpha, as the nest would receive them.
std::vector<Vec2> random_trips(Rng& rng, int trips, int points_per_trip, double half_side_m) {
  std::vector<Vec2> out;
  for (int t = 0; t < trips; ++t) {
    Vec2 p{rng.uniform(-half_side_m, half_side_m), rng.uniform(-half_side_m, half_side_m)};
    for (int k = 0; k < points_per_trip; ++k) {
      out.push_back(p);
      p += Vec2::from_polar(rng.uniform(0.3, 0.9), rng.uniform(0, kTwoPi));
    }
  }
  return out;
}

bool linear_inside_any(const ClusterMap& map, Vec2 p) {
  for (const Cluster& c : map.clusters()) {
    if (disc_contains(c.circle(), p)) return true;
  }
  return false;
}

void run(ClusterMap& map, std::uint64_t seed, int updates, std::size_t* points_added) {
  Rng rng(seed);
  for (int u = 0; u < updates; ++u) {
    const std::vector<Vec2> pts = random_trips(rng, 1 + rng.below(8), 1 + rng.below(20), 7.0);
    map.add_points(pts);
    *points_added += pts.size();
    map.update();
  }
}

TEST(ClusterMapProperties, DeterministicAcrossInstances) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    for (const MergeRule rule : {MergeRule::kPaperEquation1, MergeRule::kAuthorsCode}) {
      ClusterMapParams p;
      p.merge_rule = rule;
      ClusterMap a(p);
      ClusterMap b(p);
      std::size_t na = 0;
      std::size_t nb = 0;
      run(a, seed, 60, &na);
      run(b, seed, 60, &nb);
      EXPECT_EQ(a.clusters(), b.clusters()) << "seed " << seed;
      EXPECT_EQ(a.singletons(), b.singletons()) << "seed " << seed;
    }
  }
}

TEST(ClusterMapProperties, InvariantsHoldAfterEveryUpdate) {
  for (std::uint64_t seed = 100; seed < 120; ++seed) {
    ClusterMapParams params;
    params.tau = 0.3 + 0.05 * static_cast<double>(seed - 100);  // from mostly refused to merged
    ClusterMap map(params);
    Rng rng(seed);
    std::size_t added = 0;
    for (int u = 0; u < 40; ++u) {
      const std::vector<Vec2> pts = random_trips(rng, 1 + rng.below(6), 1 + rng.below(25), 6.0);
      map.add_points(pts);
      added += pts.size();
      const std::size_t clusters_before = map.clusters().size();
      const UpdateStats s = map.update();
      std::size_t members = 0;
      for (std::size_t k = 0; k < map.clusters().size(); ++k) {
        const Cluster& c = map.clusters()[k];
        members += c.members.size();
        EXPECT_EQ(c.visits, c.members.size());  // paper mode: one visit per point
        for (const Vec2 m : c.members) {
          EXPECT_LE(distance(m, c.center), c.radius_m + 1e-9);
        }
        if (k > 0) {
          EXPECT_GT(c.id, map.clusters()[k - 1].id);  // creation order kept
        }
      }
      // No point is lost or duplicated: every reported point is a member or a singleton.
      EXPECT_EQ(members + map.singletons().size(), added) << "seed " << seed << " update " << u;
      // A singleton is memoised only when no stored one lies within eps, and none is added
      // any other way, so stored singletons stay pairwise farther apart than eps.
      const std::vector<Vec2>& single = map.singletons();
      for (std::size_t i = 0; i < single.size(); ++i) {
        for (std::size_t j = i + 1; j < single.size(); ++j) {
          EXPECT_GT(distance(single[i], single[j]), params.eps_m());
        }
      }
      // Bookkeeping: every new point goes exactly one way; cluster count changes as reported.
      EXPECT_EQ(s.points_absorbed + s.dbscan_points + s.pair_clusters + s.singletons_memoised,
                s.new_points);
      EXPECT_EQ(s.clusters_added, s.pair_clusters + s.dbscan_clusters - s.merges_accepted);
      EXPECT_EQ(s.cluster_count, clusters_before + s.clusters_added);
      EXPECT_EQ(s.cluster_count, map.clusters().size());
      EXPECT_EQ(s.singleton_count, single.size());
    }
  }
}

TEST(ClusterMapProperties, InsideAnyMatchesLinearScan) {
  ClusterMap map;
  std::size_t added = 0;
  run(map, 77, 80, &added);
  Rng rng(78);
  for (int f = 0; f < 30; ++f) {  // forced clusters of varied sizes, some huge
    map.add_cluster(
        {{rng.uniform(-8, 8), rng.uniform(-8, 8)}, rng.uniform(0.1, f % 10 ? 1.0 : 6.0)}, 1);
  }
  map.erase_cluster(3);
  ASSERT_GT(map.clusters().size(), 20u);
  int inside = 0;
  for (int q = 0; q < 20000; ++q) {
    const Vec2 p{rng.uniform(-12, 12), rng.uniform(-12, 12)};
    const bool want = linear_inside_any(map, p);
    ASSERT_EQ(map.inside_any(p), want) << p.x << ", " << p.y;
    inside += want;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_LT(inside, 19000);
}

}  // namespace
}  // namespace sf
