#include "clustering/circle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/angle.h"
#include "core/rng.h"

namespace sf {
namespace {

struct Box {
  double lo_x, lo_y, hi_x, hi_y;
};

Box box_of(const Circle& c) {
  return {c.center.x - c.radius_m, c.center.y - c.radius_m, c.center.x + c.radius_m,
          c.center.y + c.radius_m};
}

/// Midpoint-rule area of {in a and in b} (or {in a or in b}) over `box` split into
/// cells_per_side^2 cells; `cell_m` receives the larger cell side.
double grid_area(const Circle& a, const Circle& b, bool want_union, Box box, int cells_per_side,
                 double* cell_m) {
  const double hx = (box.hi_x - box.lo_x) / cells_per_side;
  const double hy = (box.hi_y - box.lo_y) / cells_per_side;
  *cell_m = std::max(hx, hy);
  long hits = 0;
  for (int i = 0; i < cells_per_side; ++i) {
    for (int j = 0; j < cells_per_side; ++j) {
      const Vec2 p{box.lo_x + (i + 0.5) * hx, box.lo_y + (j + 0.5) * hy};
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
    // Midpoint-rule error grows with the boundary length inside the box times the cell
    // side; boundary cells mostly cancel, so 2% of that bound holds with margin (the measured
    // worst is under 0.5%).
    const double perimeter = 2.0 * kPi * (a.radius_m + b.radius_m);
    const Box ba = box_of(a);
    const Box bb = box_of(b);
    const Box overlap{std::max(ba.lo_x, bb.lo_x), std::max(ba.lo_y, bb.lo_y),
                      std::min(ba.hi_x, bb.hi_x), std::min(ba.hi_y, bb.hi_y)};
    double cell_m = 0.0;
    if (overlap.lo_x < overlap.hi_x && overlap.lo_y < overlap.hi_y) {
      const double want = grid_area(a, b, false, overlap, 300, &cell_m);
      EXPECT_NEAR(intersection_area(a, b), want, 0.02 * perimeter * cell_m + 1e-12)
          << "pair " << pair;
    } else {
      EXPECT_EQ(intersection_area(a, b), 0.0);
    }
    if (pair % 5 == 0) {  // the union needs the whole box: fewer pairs
      const Box all{std::min(ba.lo_x, bb.lo_x), std::min(ba.lo_y, bb.lo_y),
                    std::max(ba.hi_x, bb.hi_x), std::max(ba.hi_y, bb.hi_y)};
      const double want = grid_area(a, b, true, all, 400, &cell_m);
      EXPECT_NEAR(union_area(a, b), want, 0.02 * perimeter * cell_m) << "pair " << pair;
    }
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
