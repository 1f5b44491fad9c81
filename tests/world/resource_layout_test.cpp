#include "world/resource_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sf {
namespace {

constexpr double kEps = 1e-9;

ArenaParams arena_of(double size_m) {
  ArenaParams a;
  a.size_m = size_m;
  return a;
}

ResourceParams resources_of(Distribution d, std::int64_t count) {
  ResourceParams p;
  p.distribution = d;
  p.count = count;
  return p;
}

std::vector<Vec2> generate(double arena_m, const ResourceParams& p, std::uint64_t seed) {
  Rng rng(seed, StreamPurpose::kLayout);
  return generate_resources(arena_of(arena_m), p, rng);
}

/// Checks the reference's placement rules on a finished layout, by brute force.
void expect_valid_layout(const std::vector<Vec2>& items, double arena_m, double r) {
  const double forage = 0.5 * arena_m - 0.085;
  const double lo = -forage + 2.0 * r;  // IsOutOfBounds for the anchor of a 1x1 block
  const double hi = forage - 5.0 * r;   // ... and for the last cell of any block
  double min_sep_sq = INFINITY;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Vec2 p = items[i];
    EXPECT_GE(p.x, lo - kEps) << "item " << i;
    EXPECT_LE(p.x, hi + kEps) << "item " << i;
    EXPECT_GE(p.y, lo - kEps) << "item " << i;
    EXPECT_LE(p.y, hi + kEps) << "item " << i;
    EXPECT_GE(p.norm(), 0.25 + r - kEps) << "item " << i << " inside the nest clearance";
    for (std::size_t j = 0; j < i; ++j) min_sep_sq = std::min(min_sep_sq, distance_sq(p, items[j]));
  }
  if (items.size() > 1) {
    EXPECT_GE(std::sqrt(min_sep_sq), 2.0 * r - kEps);
  }
}

/// Blocks recovered from positions alone: items exactly one pitch apart along x or y are
/// linked; each connected component is one block (a chance link between blocks has
/// probability zero). Signature = (items, distinct columns); the shape must be row-major
/// from the block's lower-left item with that width, i.e. full rows and a partial last row.
using Signature = std::pair<std::int64_t, std::int64_t>;

std::vector<std::vector<std::size_t>> grid_components(const std::vector<Vec2>& items,
                                                      double pitch) {
  std::vector<std::size_t> parent(items.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const double dx = std::abs(items[i].x - items[j].x);
      const double dy = std::abs(items[i].y - items[j].y);
      const bool along_x = std::abs(dx - pitch) < kEps && dy < kEps;
      const bool along_y = std::abs(dy - pitch) < kEps && dx < kEps;
      if (along_x || along_y) parent[find(i)] = find(j);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> by_root;
  for (std::size_t i = 0; i < items.size(); ++i) by_root[find(i)].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, members] : by_root) out.push_back(members);
  return out;
}

Signature block_signature(const std::vector<Vec2>& items, const std::vector<std::size_t>& block,
                          double pitch) {
  double x0 = INFINITY, y0 = INFINITY;
  for (std::size_t i : block) {
    x0 = std::min(x0, items[i].x);
    y0 = std::min(y0, items[i].y);
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> cells;  // (row, col)
  std::int64_t width = 0;
  for (std::size_t i : block) {
    const double cx = (items[i].x - x0) / pitch;
    const double cy = (items[i].y - y0) / pitch;
    EXPECT_NEAR(cx, std::round(cx), 1e-6) << "item " << i << " off the 3r grid";
    EXPECT_NEAR(cy, std::round(cy), 1e-6) << "item " << i << " off the 3r grid";
    const auto col = static_cast<std::int64_t>(std::llround(cx));
    cells.emplace_back(static_cast<std::int64_t>(std::llround(cy)), col);
    width = std::max(width, col + 1);
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const auto expected =
        std::make_pair(static_cast<std::int64_t>(k) / width, static_cast<std::int64_t>(k) % width);
    EXPECT_EQ(cells[k], expected) << "block is not filled row by row";
  }
  return {static_cast<std::int64_t>(block.size()), width};
}

std::map<Signature, int> signatures(const std::vector<Vec2>& items, double pitch) {
  std::map<Signature, int> out;
  for (const auto& block : grid_components(items, pitch))
    ++out[block_signature(items, block, pitch)];
  return out;
}

TEST(ResourceLayout, RandomObeysPlacementRules) {
  for (double arena_m : {14.0, 10.0, 4.0}) {
    for (std::int64_t n : {1, 48, 256}) {
      const auto items = generate(arena_m, resources_of(Distribution::kRandom, n), 7);
      ASSERT_EQ(static_cast<std::int64_t>(items.size()), n);
      expect_valid_layout(items, arena_m, 0.05);
    }
  }
}

TEST(ResourceLayout, RandomFillsTheAsymmetricBoundingBox) {
  // The reference box for one item is [-(F - 2r), F - 5r]: with enough items some land in the
  // strip beyond F - 5r on the low side only (x < -(F - 5r)), which a symmetric box would not.
  const auto items = generate(4.0, resources_of(Distribution::kRandom, 300), 3);
  const double f = 2.0 - 0.085;
  const bool low_strip =
      std::any_of(items.begin(), items.end(), [&](Vec2 p) { return p.x < -(f - 5.0 * 0.05); });
  EXPECT_TRUE(low_strip);
}

TEST(ResourceLayout, ClusteredGivesNOver16FourByFourBlocks) {
  for (std::int64_t n : {16, 32, 48, 64, 80}) {
    const auto items = generate(14.0, resources_of(Distribution::kClustered, n), 11);
    ASSERT_EQ(static_cast<std::int64_t>(items.size()), n);
    expect_valid_layout(items, 14.0, 0.05);
    const std::map<Signature, int> expected = {{{16, 4}, static_cast<int>(n / 16)}};
    EXPECT_EQ(signatures(items, 0.15), expected) << "N = " << n;
  }
}

TEST(ResourceLayout, ClusteredLastBlockIsFilledRowByRow) {
  const auto items = generate(14.0, resources_of(Distribution::kClustered, 54), 5);
  ASSERT_EQ(items.size(), 54u);
  expect_valid_layout(items, 14.0, 0.05);
  const std::map<Signature, int> expected = {{{16, 4}, 3}, {{6, 4}, 1}};  // 6 = a row + 2
  EXPECT_EQ(signatures(items, 0.15), expected);
}

TEST(ResourceLayout, ClusteredHonoursSideCountAndRadius) {
  ResourceParams p = resources_of(Distribution::kClustered, 256);
  p.cluster_side = 8;
  p.cluster_count = 4;  // the CPFA-ARGoS default: 4 clusters of 8x8
  p.item_radius_m = 0.04;
  const auto items = generate(10.0, p, 2);
  ASSERT_EQ(items.size(), 256u);
  expect_valid_layout(items, 10.0, 0.04);
  const std::map<Signature, int> expected = {{{64, 8}, 4}};
  EXPECT_EQ(signatures(items, 0.12), expected);
}

TEST(ResourceLayout, PowerlawQuotasMatchTheReference) {
  // cpfa-argos.md §4.3 and arpc-reference.md §2.2 worked examples.
  const std::map<std::int64_t, std::vector<std::int64_t>> quotas = {
      {16, {4, 6, 6}},
      {32, {10, 11, 11}},
      {48, {16, 16, 16}},
      {64, {16, 16, 16, 16}},
      {80, {20, 20, 20, 20}},
      {256, {64, 64, 64, 64}},
      {512, {100, 103, 103, 103, 103}}};
  for (const auto& [n, expected] : quotas) {
    const auto groups = powerlaw_groups(n);
    ASSERT_EQ(groups.size(), expected.size()) << "N = " << n;
    for (std::size_t h = 0; h < groups.size(); ++h) {
      EXPECT_EQ(groups[h].quota, expected[h]) << "N = " << n << " group " << h;
      EXPECT_EQ(groups[h].cluster_count, std::int64_t{1} << (2 * h));
      EXPECT_EQ(groups[h].cluster_side, std::int64_t{1} << (groups.size() - 1 - h));
    }
  }
}

TEST(ResourceLayout, PowerlawQuotasSumToCountForAnyN) {
  for (std::int64_t n = 1; n <= 2000; ++n) {
    std::int64_t total = 0;
    for (const PowerlawGroup& g : powerlaw_groups(n)) {
      EXPECT_GE(g.quota, 0) << "N = " << n;
      EXPECT_LE(g.quota, g.cluster_count * g.cluster_side * g.cluster_side) << "N = " << n;
      total += g.quota;
    }
    EXPECT_EQ(total, n);
  }
}

TEST(ResourceLayout, PowerlawBlocksMatchTheWorkedExamples) {
  // (items, columns) x count, read off the reference tables (singles are (1, 1)).
  const std::map<std::int64_t, std::map<Signature, int>> expected = {
      {16, {{{4, 4}, 1}, {{4, 2}, 1}, {{2, 2}, 1}, {{1, 1}, 6}}},
      {32, {{{10, 4}, 1}, {{4, 2}, 2}, {{3, 2}, 1}, {{1, 1}, 11}}},
      {48, {{{16, 4}, 1}, {{4, 2}, 4}, {{1, 1}, 16}}},
      {64, {{{16, 8}, 1}, {{16, 4}, 1}, {{4, 2}, 4}, {{1, 1}, 16}}},
      {80, {{{20, 8}, 1}, {{16, 4}, 1}, {{4, 4}, 1}, {{4, 2}, 5}, {{1, 1}, 20}}},
      {256, {{{64, 8}, 1}, {{16, 4}, 4}, {{4, 2}, 16}, {{1, 1}, 64}}},
      {512,
       {{{100, 16}, 1},
        {{64, 8}, 1},
        {{39, 8}, 1},
        {{16, 4}, 6},
        {{7, 4}, 1},
        {{4, 2}, 25},
        {{3, 2}, 1},
        {{1, 1}, 103}}}};
  for (const auto& [n, blocks] : expected) {
    const double arena_m = n >= 256 ? 10.0 : 14.0;  // CPFA-ARGoS 10 m, ARPC 14 m
    Rng rng(21, StreamPurpose::kLayout);
    const ResourceLayout layout =
        generate_resource_layout(arena_of(arena_m), resources_of(Distribution::kPowerlaw, n), rng);
    ASSERT_EQ(static_cast<std::int64_t>(layout.positions.size()), n);
    EXPECT_EQ(layout.overlap_fallbacks, 0);
    expect_valid_layout(layout.positions, arena_m, 0.05);
    EXPECT_EQ(signatures(layout.positions, 0.15), blocks) << "N = " << n;
    std::int64_t spanned = 0;
    for (const ClusterSpan& s : layout.clusters) {
      EXPECT_EQ(s.first, spanned);
      spanned += s.count;
    }
    EXPECT_EQ(spanned, n);
  }
}

TEST(ResourceLayout, PowerlawSingleItem) {
  // The reference's quota of 0 for the first group would place 8 items for N = 1.
  const auto items = generate(14.0, resources_of(Distribution::kPowerlaw, 1), 1);
  EXPECT_EQ(items.size(), 1u);
}

TEST(ResourceLayout, PowerlawOverlapFallbackKeepsBoundsAndNest) {
  // A 3 m arena leaves the 8x8 block of N = 256 only narrow corner positions, so some seeds
  // exhaust the 201 checked draws and use the fallback.
  const ResourceParams p = resources_of(Distribution::kPowerlaw, 256);
  ASSERT_EQ(resource_layout_problem(arena_of(3.0), p), std::nullopt);
  int with_fallback = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed, StreamPurpose::kLayout);
    const ResourceLayout layout = generate_resource_layout(arena_of(3.0), p, rng);
    ASSERT_EQ(layout.positions.size(), 256u);
    if (layout.overlap_fallbacks == 0) continue;
    ++with_fallback;
    for (const Vec2 q : layout.positions) {
      EXPECT_GE(q.norm(), 0.30 - kEps);
      EXPECT_LE(std::max(std::abs(q.x), std::abs(q.y)), 1.5 - 0.085 - 0.1 + kEps);
    }
  }
  EXPECT_GT(with_fallback, 0);
}

TEST(ResourceLayout, SameSeedSameLayoutOtherSeedOtherLayout) {
  for (Distribution d :
       {Distribution::kRandom, Distribution::kClustered, Distribution::kPowerlaw}) {
    const ResourceParams p = resources_of(d, 48);
    EXPECT_EQ(generate(14.0, p, 42), generate(14.0, p, 42));
    EXPECT_NE(generate(14.0, p, 42), generate(14.0, p, 43));
  }
}

TEST(ResourceLayout, ProblemsAreReportedUpFront) {
  EXPECT_EQ(resource_layout_problem(arena_of(14.0), resources_of(Distribution::kRandom, 48)),
            std::nullopt);
  // Area: 10000 disks of r = 0.05 m (78.5 m^2) cannot fit a 5 m arena.
  const auto area =
      resource_layout_problem(arena_of(5.0), resources_of(Distribution::kRandom, 10000));
  ASSERT_TRUE(area.has_value());
  EXPECT_NE(area->find("m^2"), std::string::npos) << *area;
  // Block wider than the placement range.
  ResourceParams wide = resources_of(Distribution::kClustered, 1600);
  wide.cluster_side = 40;
  const auto fit = resource_layout_problem(arena_of(5.0), wide);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NE(fit->find("40x40"), std::string::npos) << *fit;
  // The 16x16 block of N = 512 always covers the nest in a 3 m arena.
  const auto nest =
      resource_layout_problem(arena_of(3.0), resources_of(Distribution::kPowerlaw, 512));
  ASSERT_TRUE(nest.has_value());
  EXPECT_NE(nest->find("nest"), std::string::npos) << *nest;
  // cluster_count that disagrees with count.
  ResourceParams counted = resources_of(Distribution::kClustered, 48);
  counted.cluster_count = 5;
  EXPECT_TRUE(resource_layout_problem(arena_of(14.0), counted).has_value());
  counted.cluster_count = 3;
  EXPECT_EQ(resource_layout_problem(arena_of(14.0), counted), std::nullopt);
  Rng rng(1);
  EXPECT_THROW(generate_resources(arena_of(5.0), resources_of(Distribution::kRandom, 10000), rng),
               std::invalid_argument);
}

TEST(ResourceLayout, CrowdedButNotObviouslyImpossibleFailsAfterBoundedDraws) {
  // 800 items pass the area bound of a 3 m arena but exceed random sequential packing (~400).
  const ResourceParams p = resources_of(Distribution::kRandom, 800);
  ASSERT_EQ(resource_layout_problem(arena_of(3.0), p), std::nullopt);
  Rng rng(9, StreamPurpose::kLayout);
  EXPECT_THROW(generate_resources(arena_of(3.0), p, rng), std::invalid_argument);
}

TEST(SeparationGrid, MatchesBruteForce) {
  Rng rng(77);
  SeparationGrid grid(2.0, 0.1);
  std::vector<Vec2> stored;
  for (int i = 0; i < 400; ++i) {
    const Vec2 p{rng.uniform(-2.3, 2.3), rng.uniform(-2.3, 2.3)};  // some outside the extent
    const double d = rng.uniform(0.0, 0.1);
    bool brute = false;
    for (const Vec2 q : stored) brute = brute || distance_sq(p, q) < d * d;
    EXPECT_EQ(grid.any_closer(p, d * d), brute) << "query " << i;
    grid.insert(p);
    stored.push_back(p);
  }
}

}  // namespace
}  // namespace sf
