// GPFA's visit grid: geometry, visit counting from reported trajectories (against a brute-force
// reference), and the 3x3 least-visited choice at the centre, edges and corners of the arena.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

#include "controllers/gpfa/visit_grid.h"

namespace sf {
namespace {

int col_of(const VisitGrid& g, std::int32_t cell) { return cell % g.cols(); }
int row_of(const VisitGrid& g, std::int32_t cell) { return cell / g.cols(); }

TEST(VisitGrid, CellsCoverTheArenaAndClampOutsidePoints) {
  const VisitGrid g(14.0, 1.0);
  EXPECT_EQ(g.cols(), 14);
  EXPECT_EQ(g.cell_count(), 196);
  EXPECT_EQ(g.cell_of({-6.99, -6.99}), 0);
  EXPECT_EQ(g.cell_of({6.99, 6.99}), 195);
  EXPECT_EQ(g.cell_of({0.5, 0.5}), 7 * 14 + 7);
  EXPECT_EQ(g.cell_of({-50.0, 50.0}), 13 * 14);  // outside: nearest cell
  EXPECT_EQ(g.centre_of(0), (Vec2{-6.5, -6.5}));
  EXPECT_EQ(g.centre_of(g.cell_of({0.2, -0.7})), (Vec2{0.5, -0.5}));
  // A cell size that does not divide the arena: the last column extends past the edge.
  const VisitGrid coarse(14.0, 3.0);
  EXPECT_EQ(coarse.cols(), 5);
  EXPECT_EQ(coarse.cell_of({6.9, 6.9}), 24);
}

/// Cells crossed by a segment, by dense sampling (misses only cells touched for < 1e-4 of it).
std::set<std::int32_t> sampled_cells(const VisitGrid& g, Vec2 a, Vec2 b) {
  std::set<std::int32_t> cells;
  constexpr int kSamples = 20000;
  for (int k = 0; k <= kSamples; ++k) cells.insert(g.cell_of(a + (b - a) * (double(k) / kSamples)));
  return cells;
}

TEST(VisitGrid, TrajectoryVisitsEveryCrossedCellOnceMatchingBruteForce) {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    VisitGrid g(14.0, 1.0);
    const Vec2 a{rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0)};
    const Vec2 b{rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0)};
    const std::vector<Vec2> path = {a, b};
    const std::int32_t counted = g.add_trajectory(path);
    const std::set<std::int32_t> expected = sampled_cells(g, a, b);
    std::set<std::int32_t> got;
    for (std::int32_t c = 0; c < g.cell_count(); ++c) {
      ASSERT_LE(g.visits(c), 1);
      if (g.visits(c) == 1) got.insert(c);
    }
    // Sampling can miss a corner the segment barely cuts; the exact walk never misses one.
    for (std::int32_t c : expected) EXPECT_TRUE(got.count(c)) << trial << " cell " << c;
    EXPECT_LE(got.size(), expected.size() + 2) << trial;
    EXPECT_EQ(counted, static_cast<std::int32_t>(got.size()));
    // The crossed cells form a 4-connected chain (no jumps).
    for (std::int32_t c : got) {
      bool has_neighbour = got.size() == 1;
      for (std::int32_t d : got)
        has_neighbour |=
            std::abs(col_of(g, c) - col_of(g, d)) + std::abs(row_of(g, c) - row_of(g, d)) == 1;
      EXPECT_TRUE(has_neighbour) << trial;
    }
  }
}

TEST(VisitGrid, AReportCountsACellOnceAndEveryReportCounts) {
  VisitGrid g(14.0, 1.0);
  // A path that leaves the cell of (0.5, 0.5) and comes back: still one visit there.
  const std::vector<Vec2> loop = {{0.5, 0.5}, {1.5, 0.5}, {0.6, 0.6}, {0.5, 1.5}, {0.4, 0.4}};
  EXPECT_EQ(g.add_trajectory(loop), 3);
  EXPECT_EQ(g.visits(g.cell_of({0.5, 0.5})), 1);
  EXPECT_EQ(g.visits(g.cell_of({1.5, 0.5})), 1);
  EXPECT_EQ(g.visits(g.cell_of({0.5, 1.5})), 1);
  EXPECT_EQ(g.cells_visited(), 3);
  const std::vector<Vec2> single = {{0.5, 0.5}};
  EXPECT_EQ(g.add_trajectory(single), 1);
  EXPECT_EQ(g.visits(g.cell_of({0.5, 0.5})), 2);
  EXPECT_EQ(g.cells_visited(), 3);
  EXPECT_EQ(g.add_trajectory({}), 0);
  // Points outside the grid move to its nearest point first: this path runs along row 7 only.
  const std::vector<Vec2> from_outside = {{-20.0, 0.5}, {-6.5, 0.5}};
  EXPECT_EQ(g.add_trajectory(from_outside), 1);
  EXPECT_EQ(g.visits(7 * 14), 1);
}

TEST(VisitGrid, PointsRuleNeedsEnoughPointsInACell) {
  VisitGrid g(14.0, 1.0);
  // Four points in one cell, two spilled into its east neighbour.
  const std::vector<Vec2> points = {{0.2, 0.2}, {0.8, 0.2}, {1.05, 0.3},
                                    {1.1, 0.5}, {0.8, 0.8}, {0.2, 0.8}};
  EXPECT_EQ(g.add_points(points, 3), 1);
  EXPECT_EQ(g.visits(g.cell_of({0.5, 0.5})), 1);
  EXPECT_EQ(g.visits(g.cell_of({1.5, 0.5})), 0);
  EXPECT_EQ(g.add_points(points, 2), 2);
  EXPECT_EQ(g.visits(g.cell_of({0.5, 0.5})), 2);
  EXPECT_EQ(g.visits(g.cell_of({1.5, 0.5})), 1);
  EXPECT_EQ(g.add_points(points, 1), 2);  // each cell once per report however many points
  EXPECT_EQ(g.visits(g.cell_of({0.5, 0.5})), 3);
}

/// Marks `cell` visited `n` times with one-point reports.
void visit(VisitGrid& g, std::int32_t cell, int n) {
  const std::vector<Vec2> p = {g.centre_of(cell)};
  for (int k = 0; k < n; ++k) g.add_trajectory(p);
}

TEST(VisitGrid, PicksTheLeastVisitedCellOfTheBlock) {
  VisitGrid g(14.0, 1.0);
  const std::int32_t centre = g.cell_of({0.5, 0.5});
  const std::int32_t least = centre + 14 - 1;  // north-west neighbour
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const std::int32_t c = centre + dr * 14 + dc;
      visit(g, c, c == least ? 1 : 3);
    }
  // Unvisited cells outside the block are not candidates.
  EXPECT_EQ(g.visits(centre + 2), 0);
  Rng rng(1);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(g.least_visited_around(centre, rng), least);
  // At the corner the block is clipped to 4 cells: the least of those.
  visit(g, 0, 2);
  visit(g, 1, 2);
  visit(g, 15, 2);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(g.least_visited_around(0, rng), 14);
}

/// Counts how often each cell is chosen from an all-zero grid around `cell`.
std::vector<int> choice_histogram(std::int32_t cell, int draws, std::uint64_t seed) {
  VisitGrid g(14.0, 1.0);
  Rng rng(seed);
  std::vector<int> hist(static_cast<size_t>(g.cell_count()), 0);
  for (int k = 0; k < draws; ++k) ++hist[static_cast<size_t>(g.least_visited_around(cell, rng))];
  return hist;
}

void expect_uniform_block(std::int32_t cell, int block_size) {
  const VisitGrid g(14.0, 1.0);
  const int draws = 9000;
  const std::vector<int> hist = choice_histogram(cell, draws, 3);
  int chosen_cells = 0;
  for (std::int32_t c = 0; c < g.cell_count(); ++c) {
    if (hist[static_cast<size_t>(c)] == 0) continue;
    ++chosen_cells;
    EXPECT_LE(std::abs(col_of(g, c) - col_of(g, cell)), 1);
    EXPECT_LE(std::abs(row_of(g, c) - row_of(g, cell)), 1);
    // Uniform within +-5 standard deviations.
    const double p = 1.0 / block_size;
    const double sd = std::sqrt(draws * p * (1 - p));
    EXPECT_NEAR(hist[static_cast<size_t>(c)], draws * p, 5 * sd) << "cell " << c;
  }
  EXPECT_EQ(chosen_cells, block_size);
}

TEST(VisitGrid, TiesAreBrokenUniformlyInsideTheClippedBlock) {
  expect_uniform_block(7 * 14 + 7, 9);   // interior
  expect_uniform_block(7 * 14 + 0, 6);   // west edge
  expect_uniform_block(13 * 14 + 5, 6);  // north edge
  expect_uniform_block(0, 4);            // south-west corner
  expect_uniform_block(195, 4);          // north-east corner
}

TEST(VisitGrid, TieBreaksFollowTheStream) {
  EXPECT_EQ(choice_histogram(7 * 14 + 7, 200, 11), choice_histogram(7 * 14 + 7, 200, 11));
  EXPECT_NE(choice_histogram(7 * 14 + 7, 200, 11), choice_histogram(7 * 14 + 7, 200, 12));
  // No tie: no draw, so the stream does not move.
  VisitGrid g(14.0, 1.0);
  const std::int32_t corner = 0;
  visit(g, 1, 1);
  visit(g, 14, 1);
  visit(g, 15, 1);
  Rng a(5), b(5);
  EXPECT_EQ(g.least_visited_around(corner, a), corner);
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

}  // namespace
}  // namespace sf
