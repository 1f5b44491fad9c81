// Square-spiral geometry: leg lengths, corners, radius and clip bounds, coverage without gaps,
// legs driven in steps, and the interlocking of DDSA spirals.
#include "motion/spiral.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace sf {
namespace {

using Path = std::vector<Vec2>;  // polyline: start point, then every waypoint

Path follow(SquareSpiral s, Vec2 start, int max_waypoints = 100000) {
  Path path{start};
  for (int n = 0; n < max_waypoints && !s.finished(); ++n) {
    path.push_back(s.waypoint());
    s.advance();
  }
  return path;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len_sq = ab.norm_sq();
  const double t = len_sq > 0.0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

double path_distance(Vec2 p, const std::vector<Path>& paths) {
  double best = kUnboundedM;
  for (const Path& path : paths)
    for (size_t k = 1; k < path.size(); ++k)
      best = std::min(best, segment_distance(p, path[k - 1], path[k]));
  return best;
}

/// Largest distance from a point of the square (centre, half side) to the paths, on a fine grid.
double worst_gap(const std::vector<Path>& paths, Vec2 centre, double half_m, int samples = 161) {
  double worst = 0.0;
  for (int ix = 0; ix < samples; ++ix)
    for (int iy = 0; iy < samples; ++iy) {
      const double fx = -1.0 + 2.0 * ix / (samples - 1);
      const double fy = -1.0 + 2.0 * iy / (samples - 1);
      worst = std::max(worst, path_distance(centre + Vec2{fx * half_m, fy * half_m}, paths));
    }
  return worst;
}

/// Coverage criterion, in gaps: every point of the covered square lies within gap / sqrt(2) of the
/// path (the detection radius r of DDSA's gap = r sqrt(2)).
constexpr double kCovered = 0.70710678118654752 + 1e-9;

double chebyshev(Vec2 a, Vec2 b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

TEST(Spiral, PlainLegsAreOneOneTwoTwoThreeThree) {
  for (std::int64_t leg = 0; leg < 40; ++leg) EXPECT_EQ(spiral_leg_gaps(leg, 1, 1), leg / 2 + 1);
}

TEST(Spiral, DdsaLegsMatchFrickeRecursiveForm) {
  // Fricke et al. 2016: N = E = i, then 2i + R, then + 2R per circuit; S = W = N + i, then N + R.
  for (std::int64_t robots = 1; robots <= 8; ++robots)
    for (std::int64_t i = 1; i <= robots; ++i) {
      std::int64_t north = 0;
      for (std::int64_t c = 0; c < 12; ++c) {
        north = c == 0 ? i : (c == 1 ? 2 * i + robots : north + 2 * robots);
        const std::int64_t south = north + (c == 0 ? i : robots);
        EXPECT_EQ(spiral_leg_gaps(4 * c + 0, i, robots), north);
        EXPECT_EQ(spiral_leg_gaps(4 * c + 1, i, robots), north);
        EXPECT_EQ(spiral_leg_gaps(4 * c + 2, i, robots), south);
        EXPECT_EQ(spiral_leg_gaps(4 * c + 3, i, robots), south);
      }
    }
}

TEST(Spiral, CornersOfThePlainSpiral) {
  const double g = 0.5;
  const Vec2 c{1.0, -2.0};
  const Path path = follow(make_square_spiral(c, g, 3 * g), c);
  // Radius 3 gaps: after the corner (-3, -3) the next, (-3, 4), lies beyond; that leg is cut at
  // the radius, at (-3, 3), and closes the ring.
  const std::vector<Vec2> expected_gaps = {{0, 1},  {1, 1},   {1, -1},  {-1, -1}, {-1, 2},
                                           {2, 2},  {2, -2},  {-2, -2}, {-2, 3},  {3, 3},
                                           {3, -3}, {-3, -3}, {-3, 3}};
  ASSERT_EQ(path.size(), 1 + expected_gaps.size());
  for (size_t k = 0; k < expected_gaps.size(); ++k) {
    EXPECT_NEAR(path[k + 1].x, c.x + g * expected_gaps[k].x, 1e-12) << k;
    EXPECT_NEAR(path[k + 1].y, c.y + g * expected_gaps[k].y, 1e-12) << k;
  }
}

TEST(Spiral, StaysWithinItsRadiusAndStopsBeforeTheNextCornerBeyondIt) {
  for (double radius : {0.1, 0.5, 0.73, 1.0, 2.5}) {
    SquareSpiral s = make_square_spiral({0.3, 0.4}, 0.18, radius);
    const Path path = follow(s, s.centre);
    for (const Vec2& p : path) EXPECT_LE(chebyshev(p, s.centre), radius + 1e-12);
    while (!s.finished()) s.advance();
    EXPECT_GT(chebyshev(s.leg_end(), s.centre), radius) << radius;
  }
}

TEST(Spiral, CoversItsRadiusSquareWithinGapOverRootTwo) {
  // Between closed rings the worst point is gap / 2 away; beside the corners of the outermost
  // ring, up to 5/8 gap. A radius between multiples of the gap covers its last whole multiple.
  for (double radius_gaps : {1.0, 2.0, 3.0, 6.0, 2.5, 4.7}) {
    const double g = 0.18;
    const Vec2 c{-1.0, 2.0};
    const Path path = follow(make_square_spiral(c, g, radius_gaps * g + 1e-9), c);
    const double covered = std::floor(radius_gaps) * g;
    const double worst = worst_gap({path}, c, covered);
    EXPECT_LE(worst, kCovered * g) << radius_gaps;
    EXPECT_GE(worst, 0.5 * g) << radius_gaps;
    // A gap further out coverage fails.
    EXPECT_GT(worst_gap({path}, c, covered + g), 0.9 * g) << radius_gaps;
  }
}

TEST(Spiral, StepsSplitLegsWithoutChangingThePath) {
  for (double clip : {kUnboundedM, 1.5}) {  // 1.5: legs clipped, drives between them
    const SquareSpiral whole = make_square_spiral({1.0, 0.8}, 0.2, 1.0, clip);
    SquareSpiral stepped = whole;
    stepped.max_step_m = 0.3;
    const Path a = follow(whole, whole.centre);
    const Path b = follow(stepped, stepped.centre);
    ASSERT_GT(b.size(), a.size());
    // Every corner of the whole path appears in the stepped one, in order, and every waypoint
    // of the stepped one lies on the whole path.
    size_t j = 0;
    for (const Vec2& corner : a) {
      while (j < b.size() && distance(b[j], corner) > 1e-9) ++j;
      ASSERT_LT(j, b.size());
    }
    for (const Vec2& w : b) EXPECT_LT(path_distance(w, {a}), 1e-9);
    // Unclipped, every drive is a step of at most 0.3 m (clipped, the drives along the clip
    // edge from one leg to the next are not legs and are not split).
    if (clip == kUnboundedM) {
      for (size_t k = 1; k < b.size(); ++k) EXPECT_LE(distance(b[k - 1], b[k]), 0.3 + 1e-9);
    }
  }
}

TEST(Spiral, DdsaSpiralsInterlockWithoutOverlap) {
  const double g = 0.18;
  for (std::int64_t robots : {2, 3, 6}) {
    std::vector<Path> paths;
    std::vector<std::vector<std::int64_t>> legs;
    for (std::int64_t i = 1; i <= robots; ++i) {
      SquareSpiral s = make_ddsa_spiral({0, 0}, i, robots, g);
      s.max_radius_m = 20 * g + 1e-9;
      paths.push_back(follow(s, s.centre));
    }
    // Two axis-aligned segments of different robots never share a stretch of positive length,
    // except the first N legs, which all leave the nest along the same line.
    for (size_t a = 0; a < paths.size(); ++a)
      for (size_t b = a + 1; b < paths.size(); ++b)
        for (size_t ka = 2; ka < paths[a].size(); ++ka)
          for (size_t kb = 2; kb < paths[b].size(); ++kb) {
            const Vec2 p0 = paths[a][ka - 1], p1 = paths[a][ka];
            const Vec2 q0 = paths[b][kb - 1], q1 = paths[b][kb];
            const bool pv = p0.x == p1.x, qv = q0.x == q1.x;
            if (pv != qv) continue;
            const double track_p = pv ? p0.x : p0.y, track_q = qv ? q0.x : q0.y;
            if (std::abs(track_p - track_q) > 1e-9) continue;
            const double lo = std::max(pv ? std::min(p0.y, p1.y) : std::min(p0.x, p1.x),
                                       qv ? std::min(q0.y, q1.y) : std::min(q0.x, q1.x));
            const double hi = std::min(pv ? std::max(p0.y, p1.y) : std::max(p0.x, p1.x),
                                       qv ? std::max(q0.y, q1.y) : std::max(q0.x, q1.x));
            EXPECT_LE(hi - lo, 1e-9) << robots << " robots " << a << "/" << b;
          }
    // Together they cover the plane around the nest within half a gap.
    EXPECT_LE(worst_gap(paths, {0, 0}, 12 * g, 121), kCovered * g) << robots;
    // Each alone does not (its own tracks are `robots` gaps apart).
    EXPECT_GT(worst_gap({paths[0]}, {0, 0}, 12 * g, 61), g) << robots;
  }
}

TEST(Spiral, ClippedDdsaSpiralsStayInsideAndStillCoverTheSquare) {
  const double g = 0.18, half = 1.5;
  const std::int64_t robots = 4;
  std::vector<Path> paths;
  for (std::int64_t i = 1; i <= robots; ++i) {
    const SquareSpiral s = make_ddsa_spiral({0, 0}, i, robots, g, half);
    const Path path = follow(s, s.centre);
    SquareSpiral end = s;
    int steps = 0;
    while (!end.finished() && steps++ < 100000) end.advance();
    EXPECT_TRUE(end.finished()) << i;
    for (const Vec2& p : path) EXPECT_LE(chebyshev(p, {0, 0}), half + 1e-12);
    paths.push_back(path);
  }
  // The outermost inside track is within a gap of the edge: within half a gap of the paths lies
  // every point of the square shrunk by half a gap.
  EXPECT_LE(worst_gap(paths, {0, 0}, half - g / 2, 121), kCovered * g);
}

TEST(Spiral, ClippedPlainSpiralAtACornerOfTheArena) {
  const double g = 0.18, half = 2.0, radius = 5 * g + 1e-9;
  const Vec2 c{1.7, -1.8};  // near the south-east corner: most of its square lies outside
  const SquareSpiral s = make_square_spiral(c, g, radius, half);
  const Path path = follow(s, c);
  for (const Vec2& p : path) EXPECT_LE(chebyshev(p, {0, 0}), half + 1e-12);
  // Coverage of the part of the spiral's square inside the arena (sampled on a grid).
  double worst = 0.0;
  for (int ix = 0; ix <= 60; ++ix)
    for (int iy = 0; iy <= 60; ++iy) {
      const Vec2 p = c + Vec2{radius * (-1.0 + ix / 30.0), radius * (-1.0 + iy / 30.0)};
      if (std::abs(p.x) > half - g / 2 || std::abs(p.y) > half - g / 2) continue;
      worst = std::max(worst, path_distance(p, {path}));
    }
  EXPECT_LE(worst, kCovered * g);
}

TEST(Spiral, CopiesResumeWhereTheyLeft) {
  static_assert(std::is_trivially_copyable_v<SquareSpiral>);
  SquareSpiral s = make_ddsa_spiral({0, 0}, 2, 5, 0.18, 1.0);
  for (int k = 0; k < 7; ++k) s.advance();
  const SquareSpiral saved = s;
  const Path a = follow(s, {0, 0});
  for (int k = 0; k < 3; ++k) s.advance();  // the robot moves on; the saved copy is unaffected
  const Path b = follow(saved, {0, 0});
  EXPECT_EQ(a, b);
}

TEST(Spiral, AdvanceIfReachedFollowsWithinTolerance) {
  SquareSpiral s = make_square_spiral({0, 0}, 0.2, 1.0);
  const Vec2 first = s.waypoint();
  EXPECT_FALSE(spiral_advance_if_reached(s, {0, 0}, 0.05));
  EXPECT_EQ(s.waypoint(), first);
  EXPECT_TRUE(spiral_advance_if_reached(s, first + Vec2{0.03, 0.0}, 0.05));
  EXPECT_NE(s.waypoint(), first);
  EXPECT_EQ(s.waypoints_reached, 1);
}

}  // namespace
}  // namespace sf
