#include "spatial/uniform_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "core/rng.h"

namespace sf {
namespace {

using Indices = std::vector<std::uint32_t>;

Indices brute_within(std::span<const Vec2> pts, const std::vector<bool>& alive, Vec2 p, double r) {
  Indices out;
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    if (alive[i] && distance_sq(pts[i], p) <= r * r) out.push_back(i);
  }
  return out;
}

Indices grid_within(const UniformGrid& g, Vec2 p, double r) {
  Indices out;
  g.for_each_within(p, r, [&](std::uint32_t i) { out.push_back(i); });
  return out;
}

/// Checks the documented order: ascending cell, then ascending index inside a cell.
void expect_documented_order(const UniformGrid& g, std::span<const Vec2> pts, const Indices& got) {
  for (std::size_t k = 1; k < got.size(); ++k) {
    const int ca = g.cell_of(pts[got[k - 1]]);
    const int cb = g.cell_of(pts[got[k]]);
    EXPECT_TRUE(ca < cb || (ca == cb && got[k - 1] < got[k])) << "position " << k;
  }
}

std::vector<Vec2> random_points(Rng& rng, std::size_t n, GridBounds b, double outside_fraction) {
  std::vector<Vec2> pts(n);
  const double w = b.max.x - b.min.x;
  const double h = b.max.y - b.min.y;
  for (Vec2& p : pts) {
    const bool outside = rng.uniform01() < outside_fraction;
    const double spread = outside ? 1.5 : 0.0;  // outside points land up to 1.5 extents away
    p = {rng.uniform(b.min.x - spread * w, b.max.x + spread * w),
         rng.uniform(b.min.y - spread * h, b.max.y + spread * h)};
  }
  return pts;
}

TEST(UniformGrid, MatchesBruteForceOverManySeeds) {
  UniformGrid grid;  // reused across seeds: exercises capacity reuse
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const GridBounds b{{rng.uniform(-20, 0), rng.uniform(-20, 0)},
                       {rng.uniform(0.5, 20), rng.uniform(0.5, 20)}};
    const auto n = static_cast<std::size_t>(rng.below(600));
    const std::vector<Vec2> pts = random_points(rng, n, b, 0.1);
    const double cell = rng.uniform(0.05, 5.0);
    grid.rebuild(pts, cell, b);
    ASSERT_EQ(grid.size(), n);
    const std::vector<bool> alive(n, true);
    for (int q = 0; q < 40; ++q) {
      const Vec2 p{rng.uniform(b.min.x - 5, b.max.x + 5), rng.uniform(b.min.y - 5, b.max.y + 5)};
      const double r = q % 10 == 0 ? rng.uniform(5.0, 40.0) : rng.uniform(0.0, 3.0);
      Indices got = grid_within(grid, p, r);
      expect_documented_order(grid, pts, got);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute_within(pts, alive, p, r)) << "seed " << seed << " query " << q;
      EXPECT_EQ(grid.count_within(p, r), got.size());
    }
  }
}

TEST(UniformGrid, RemovalMatchesBruteForceAndKeepsOrder) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(1000 + seed);
    const GridBounds b{{0, 0}, {10, 10}};
    const std::vector<Vec2> pts = random_points(rng, 400, b, 0.05);
    UniformGrid grid;
    grid.rebuild(pts, 0.7, b);
    std::vector<bool> alive(pts.size(), true);
    for (int step = 0; step < 300; ++step) {
      const auto victim = static_cast<std::uint32_t>(rng.below(pts.size()));
      grid.remove(victim);  // repeats exercise the "already removed" path
      alive[victim] = false;
      EXPECT_FALSE(grid.contains(victim));
      if (step % 10 != 0) continue;
      const Vec2 p{rng.uniform(-2, 12), rng.uniform(-2, 12)};
      const double r = rng.uniform(0.0, 4.0);
      Indices got = grid_within(grid, p, r);
      expect_documented_order(grid, pts, got);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute_within(pts, alive, p, r)) << "seed " << seed << " step " << step;
    }
    EXPECT_EQ(grid.live_count(),
              static_cast<std::size_t>(std::count(alive.begin(), alive.end(), true)));
  }
}

TEST(UniformGrid, RebuildClearsRemovals) {
  const std::vector<Vec2> pts = {{1, 1}, {1.1, 1}, {5, 5}};
  UniformGrid grid;
  grid.rebuild(pts, 1.0, {{0, 0}, {6, 6}});
  grid.remove(1);
  EXPECT_EQ(grid_within(grid, {1, 1}, 0.5), (Indices{0}));
  grid.rebuild(pts, 1.0, {{0, 0}, {6, 6}});
  EXPECT_EQ(grid_within(grid, {1, 1}, 0.5), (Indices{0, 1}));
}

TEST(UniformGrid, BoundaryAndOutsidePointsAreFound) {
  const GridBounds b{{0, 0}, {4, 4}};
  // Corners, edges, exactly on cell borders, and far outside on every side.
  const std::vector<Vec2> pts = {{0, 0}, {4, 4},    {4, 0},   {0, 4},   {2, 2},
                                 {1, 0}, {-100, 2}, {2, 250}, {37, -8}, {-3, -3}};
  UniformGrid grid;
  grid.rebuild(pts, 1.0, b);
  const std::vector<bool> alive(pts.size(), true);
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    Indices got = grid_within(grid, pts[i], 0.0);  // radius 0 still finds the point itself
    EXPECT_EQ(got, (Indices{i}));
  }
  for (const double r : {0.5, 1.0, 3.0, 50.0, 500.0}) {
    for (const Vec2 p : {Vec2{-100, 2.5}, Vec2{40, -10}, Vec2{2, 2}, Vec2{4.5, 4.5}}) {
      Indices got = grid_within(grid, p, r);
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, brute_within(pts, alive, p, r)) << "r " << r;
    }
  }
}

TEST(UniformGrid, InclusiveRadius) {
  const std::vector<Vec2> pts = {{3, 0}, {0, 4}};
  UniformGrid grid;
  grid.rebuild(pts, 1.0, {{-1, -1}, {5, 5}});
  EXPECT_EQ(grid_within(grid, {0, 0}, 3.0), (Indices{0}));
  EXPECT_EQ(grid.count_within({0, 0}, 4.0), 2u);
  EXPECT_EQ(grid.count_within({0, 0}, 2.999), 0u);
  EXPECT_EQ(grid.count_within({0, 0}, -1.0), 0u);
}

TEST(UniformGrid, DegenerateLayoutsStayCorrect) {
  Rng rng(7);
  const std::vector<Vec2> pts = random_points(rng, 300, {{0, 0}, {10, 10}}, 0.0);
  const std::vector<bool> alive(pts.size(), true);
  struct Case {
    double cell;
    GridBounds b;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {0.0, {{0, 0}, {10, 10}}},    // invalid cell size: one cell
      {-1.0, {{0, 0}, {10, 10}}},   // invalid cell size
      {nan, {{0, 0}, {10, 10}}},    // invalid cell size
      {1e-6, {{0, 0}, {10, 10}}},   // far too many cells: coarsened
      {1.0, {{5, 5}, {5, 5}}},      // zero-extent bounds
      {1.0, {{10, 10}, {0, 0}}},    // inverted bounds
      {1.0, {{nan, 0}, {10, 10}}},  // non-finite bounds
  };
  for (const Case& c : cases) {
    UniformGrid grid;
    grid.rebuild(pts, c.cell, c.b);
    EXPECT_LE(grid.cell_count(), UniformGrid::kMaxCells);
    for (int q = 0; q < 30; ++q) {
      const Vec2 p{rng.uniform(-1, 11), rng.uniform(-1, 11)};
      const double r = rng.uniform(0, 3);
      Indices got = grid_within(grid, p, r);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, brute_within(pts, alive, p, r)) << "cell " << c.cell;
    }
  }
}

TEST(UniformGrid, CandidatesAreASupersetAndEarlyStopWorks) {
  Rng rng(11);
  const std::vector<Vec2> pts = random_points(rng, 500, {{0, 0}, {10, 10}}, 0.0);
  UniformGrid grid;
  grid.rebuild(pts, 1.0, {{0, 0}, {10, 10}});
  const Vec2 p{5, 5};
  Indices candidates;
  grid.for_each_candidate(p, 1.5, [&](std::uint32_t i) { candidates.push_back(i); });
  const Indices within = grid_within(grid, p, 1.5);
  std::sort(candidates.begin(), candidates.end());
  for (const std::uint32_t i : within) {
    EXPECT_TRUE(std::binary_search(candidates.begin(), candidates.end(), i));
  }
  EXPECT_GT(candidates.size(), within.size());
  int calls = 0;
  grid.for_each_within(p, 1.5, [&](std::uint32_t) { return ++calls < 3; });
  EXPECT_EQ(calls, 3);
}

TEST(UniformGrid, EmptyInput) {
  UniformGrid grid;
  grid.rebuild({}, 1.0, bounds_of({}));
  EXPECT_EQ(grid.count_within({0, 0}, 10.0), 0u);
  EXPECT_EQ(grid.live_count(), 0u);
  grid.remove(3);  // unknown index: no effect
  EXPECT_FALSE(grid.contains(0));
}

}  // namespace
}  // namespace sf
