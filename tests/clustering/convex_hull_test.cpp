#include "clustering/convex_hull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/rng.h"

namespace sf {
namespace {

double brute_max_distance(const std::vector<Vec2>& pts, Vec2 from) {
  double best = 0.0;
  for (const Vec2 p : pts) best = std::max(best, distance(p, from));
  return best;
}

TEST(ConvexHull, FarthestPointIsOnTheHullOverManySeeds) {
  std::vector<Vec2> scratch;
  std::vector<Vec2> hull;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    std::vector<Vec2> pts(1 + rng.below(200));
    const bool lattice = seed % 3 == 0;  // many duplicates and collinear triples
    for (Vec2& p : pts) {
      p = lattice ? Vec2{static_cast<double>(rng.below(5)), static_cast<double>(rng.below(5))}
                  : Vec2{rng.normal(0, 2), rng.normal(0, 1)};
    }
    scratch = pts;
    convex_hull(scratch, hull);
    ASSERT_FALSE(hull.empty());
    for (const Vec2 h : hull) {  // vertices are input points
      EXPECT_NE(std::find(pts.begin(), pts.end(), h), pts.end());
    }
    if (hull.size() >= 3) {  // counter-clockwise, strictly convex, all points inside
      for (std::size_t i = 0; i < hull.size(); ++i) {
        const Vec2 a = hull[i];
        const Vec2 b = hull[(i + 1) % hull.size()];
        EXPECT_GT((b - a).cross(hull[(i + 2) % hull.size()] - a), 0.0);
        for (const Vec2 p : pts) EXPECT_GE((b - a).cross(p - a), -1e-9);
      }
    }
    for (int q = 0; q < 20; ++q) {
      const Vec2 from{rng.uniform(-6, 6), rng.uniform(-6, 6)};
      EXPECT_DOUBLE_EQ(max_distance(hull, from), brute_max_distance(pts, from));
    }
    // hull_contains agrees with "adding the point leaves the hull unchanged".
    for (int q = 0; q < 20; ++q) {
      const Vec2 p =
          q < 5 ? pts[rng.below(pts.size())] : Vec2{rng.uniform(-5, 5), rng.uniform(-3, 3)};
      scratch = pts;
      scratch.push_back(p);
      std::vector<Vec2> with_p;
      convex_hull(scratch, with_p);
      if (hull.size() >= 3) {
        EXPECT_EQ(hull_contains(hull, p), with_p == hull) << "seed " << seed << " q " << q;
      } else {
        EXPECT_FALSE(hull_contains(hull, p));
      }
    }
  }
}

TEST(ConvexHull, SmallAndDegenerateInputs) {
  std::vector<Vec2> hull;
  std::vector<Vec2> pts;
  convex_hull(pts, hull);
  EXPECT_TRUE(hull.empty());
  EXPECT_EQ(max_distance(hull, {1, 1}), 0.0);
  pts = {{1, 1}, {1, 1}, {1, 1}};
  convex_hull(pts, hull);
  EXPECT_EQ(hull, (std::vector<Vec2>{{1, 1}}));
  pts = {{0, 0}, {2, 2}, {1, 1}, {3, 3}};  // collinear: the two ends
  convex_hull(pts, hull);
  EXPECT_EQ(hull, (std::vector<Vec2>{{0, 0}, {3, 3}}));
  pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}};
  convex_hull(pts, hull);
  EXPECT_EQ(hull, (std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
}

}  // namespace
}  // namespace sf
