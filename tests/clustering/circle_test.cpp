#include "clustering/circle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/angle.h"
#include "core/rng.h"

namespace sf {
namespace {

/// Midpoint-rule area of {inside a and inside b} (or a or b) over a fine grid.
double grid_area(const Circle& a, const Circle& b, bool want_union, int cells_per_side) {
  const double lo_x = std::min(a.center.x - a.radius_m, b.center.x - b.radius_m);
  const double lo_y = std::min(a.center.y - a.radius_m, b.center.y - b.radius_m);
  const double hi_x = std::max(a.center.x + a.radius_m, b.center.x + b.radius_m);
  const double hi_y = std::max(a.center.y + a.radius_m, b.center.y + b.radius_m);
  const double hx = (hi_x - lo_x) / cells_per_side;
  const double hy = (hi_y - lo_y) / cells_per_side;
  long hits = 0;
  for (int i = 0; i < cells_per_side; ++i) {
    for (int j = 0; j < cells_per_side; ++j) {
      const Vec2 p{lo_x + (i + 0.5) * hx, lo_y + (j + 0.5) * hy};
      const bool in_a = disc_contains(a, p);
      const bool in_b = disc_contains(b, p);
      hits += want_union ? (in_a || in_b) : (in_a && in_b);
    }
  }
  return static_cast<double>(hits) * hx * hy;
}

Circle random_circle(Rng& rng) {
  return {{rng.uniform(-2, 2), rng.uniform(-2, 2)}, rng.uniform(0.05, 2.0)};
}

TEST(Circle, IntersectionAndUnionMatchNumericIntegration) {
  Rng rng(42);
  int partial = 0;
  for (int pair = 0; pair < 150; ++pair) {
    const Circle a = random_circle(rng);
    const Circle b = random_circle(rng);
    const double d = distance(a.center, b.center);
    partial += d < a.radius_m + b.radius_m && d > std::abs(a.radius_m - b.radius_m);
    constexpr int kCells = 800;
    // Midpoint-rule error grows with perimeter * cell size (box side <= 8 m); boundary
    // cells cancel mostly, so 2% of that bound holds with margin (measured worst: 0.4%).
    const double tol = 0.02 * 2.0 * kPi * (a.radius_m + b.radius_m) * (8.0 / kCells) + 1e-9;
    EXPECT_NEAR(intersection_area(a, b), grid_area(a, b, false, kCells), tol) << "pair " << pair;
    EXPECT_NEAR(union_area(a, b), grid_area(a, b, true, kCells), tol) << "pair " << pair;
    EXPECT_DOUBLE_EQ(intersection_area(a, b), intersection_area(b, a));
  }
  EXPECT_GT(partial, 30);  // the lens formula itself was exercised
}

TEST(Circle, MonteCarloLens) {
  // An independent check by sampling with sf::Rng, on a lens with a known shape.
  const Circle a{{0, 0}, 1.0};
  const Circle b{{1.2, 0.3}, 0.8};
  Rng rng(9);
  constexpr int kSamples = 400000;
  int hits = 0;
  for (int s = 0; s < kSamples; ++s) {
    const Vec2 p{rng.uniform(-1, 2), rng.uniform(-1, 1.1)};  // box 3 x 2.1 covers the lens
    hits += disc_contains(a, p) && disc_contains(b, p);
  }
  const double estimate = 3.0 * 2.1 * hits / kSamples;
  EXPECT_NEAR(intersection_area(a, b), estimate, 0.01);  // ~4 standard errors
}

TEST(Circle, SpecialCases) {
  const Circle unit{{0, 0}, 1.0};
  // Disjoint and externally tangent: no area.
  EXPECT_EQ(intersection_area(unit, {{3, 0}, 1.0}), 0.0);
  EXPECT_EQ(intersection_area(unit, {{2, 0}, 1.0}), 0.0);
  EXPECT_FALSE(circles_overlap(unit, {{2, 0}, 1.0}));
  EXPECT_TRUE(circles_overlap(unit, {{1.999, 0}, 1.0}));
  // Contained (also internally tangent and concentric): the smaller disc.
  EXPECT_DOUBLE_EQ(intersection_area(unit, {{0.2, 0.1}, 0.3}), kPi * 0.09);
  EXPECT_DOUBLE_EQ(intersection_area(unit, {{0.5, 0}, 0.5}), kPi * 0.25);
  EXPECT_DOUBLE_EQ(intersection_area(unit, unit), kPi);
  EXPECT_DOUBLE_EQ(union_area(unit, unit), kPi);
  // Zero-radius circle (a point).
  EXPECT_EQ(intersection_area(unit, {{0.5, 0}, 0.0}), 0.0);
  // Two unit circles one radius apart: lens = 2*pi/3 - sqrt(3)/2.
  EXPECT_NEAR(intersection_area(unit, {{1, 0}, 1.0}), 2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0,
              1e-12);
  // Nearly tangent pairs stay in range and continuous.
  EXPECT_NEAR(intersection_area(unit, {{2 - 1e-12, 0}, 1.0}), 0.0, 1e-9);
  EXPECT_NEAR(intersection_area(unit, {{0.5 + 1e-12, 0}, 0.5}), kPi * 0.25, 1e-6);
}

TEST(Circle, PairwiseUnionArea) {
  const std::vector<Circle> two = {{{0, 0}, 1.0}, {{1, 0}, 0.7}};
  EXPECT_DOUBLE_EQ(pairwise_union_area(two), union_area(two[0], two[1]));
  const std::vector<Circle> three = {{{0, 0}, 1.0}, {{5, 0}, 1.0}, {{0, 5}, 2.0}};
  EXPECT_DOUBLE_EQ(pairwise_union_area(three), kPi * (1 + 1 + 4));
  EXPECT_EQ(pairwise_union_area({}), 0.0);
}

TEST(Circle, SmallestEnclosingCircleContainsBoth) {
  Rng rng(17);
  for (int pair = 0; pair < 500; ++pair) {
    const Circle a = random_circle(rng);
    const Circle b = random_circle(rng);
    const Circle e = smallest_enclosing_circle(a, b);
    const double d = distance(a.center, b.center);
    // Minimal: it must span the two far points on the centre line, or the bigger circle.
    const double want = std::max({0.5 * (d + a.radius_m + b.radius_m), a.radius_m, b.radius_m});
    EXPECT_NEAR(e.radius_m, want, 1e-12);
    EXPECT_LE(distance(e.center, a.center) + a.radius_m, e.radius_m + 1e-9);
    EXPECT_LE(distance(e.center, b.center) + b.radius_m, e.radius_m + 1e-9);
    // enclosing_radius about any centre is at least the minimal radius.
    const Vec2 c{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    EXPECT_GE(enclosing_radius(c, a, b), e.radius_m - 1e-12);
    EXPECT_NEAR(enclosing_radius(e.center, a, b), e.radius_m, 1e-9);
  }
}

}  // namespace
}  // namespace sf
