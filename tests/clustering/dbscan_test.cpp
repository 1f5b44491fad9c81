#include "clustering/dbscan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "core/rng.h"

namespace sf {
namespace {

/// Textbook DBSCAN with O(n^2) region queries, written independently of the grid version.
DbscanResult brute_dbscan(const std::vector<Vec2>& pts, double eps, std::uint32_t min_pts) {
  const std::size_t n = pts.size();
  std::vector<std::vector<std::size_t>> nbrs(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (distance(pts[i], pts[j]) <= eps) nbrs[i].push_back(j);
    }
  }
  DbscanResult r;
  r.labels.assign(n, kDbscanNoise);
  r.is_core.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) r.is_core[i] = nbrs[i].size() >= min_pts;
  std::vector<bool> visited(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (visited[i] || !r.is_core[i]) continue;
    const std::int32_t label = r.cluster_count++;
    std::vector<std::size_t> queue = {i};
    visited[i] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t q = queue[head];
      r.labels[q] = label;
      if (!r.is_core[q]) continue;
      for (const std::size_t j : nbrs[q]) {
        if (r.labels[j] == kDbscanNoise && !r.is_core[j]) r.labels[j] = label;
        if (!visited[j] && r.is_core[j]) {
          visited[j] = true;
          queue.push_back(j);
        }
      }
    }
  }
  return r;
}

/// Groups the core points by label: the partition, independent of label numbers.
std::vector<std::vector<std::size_t>> core_partition(const DbscanResult& r) {
  std::map<std::int32_t, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    if (r.is_core[i]) groups[r.labels[i]].push_back(i);
  }
  std::vector<std::vector<std::size_t>> out;
  for (auto& [label, members] : groups) out.push_back(members);
  std::sort(out.begin(), out.end());
  return out;
}

void expect_equivalent(const std::vector<Vec2>& pts, double eps, const DbscanResult& got,
                       const DbscanResult& want) {
  ASSERT_EQ(got.labels.size(), pts.size());
  EXPECT_EQ(got.is_core, want.is_core);
  EXPECT_EQ(got.cluster_count, want.cluster_count);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(got.labels[i] == kDbscanNoise, want.labels[i] == kDbscanNoise) << "point " << i;
  }
  EXPECT_EQ(core_partition(got), core_partition(want));
  // Border points: in a cluster that has a core point within eps.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (got.is_core[i] || got.labels[i] == kDbscanNoise) continue;
    bool ok = false;
    for (std::size_t j = 0; j < pts.size() && !ok; ++j) {
      ok = got.is_core[j] && got.labels[j] == got.labels[i] && distance(pts[i], pts[j]) <= eps;
    }
    EXPECT_TRUE(ok) << "border point " << i;
  }
  // Labels are 0..k-1 numbered by the lowest-index core point.
  std::int32_t next = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!got.is_core[i]) continue;
    ASSERT_LE(got.labels[i], next);
    if (got.labels[i] == next) ++next;
  }
  EXPECT_EQ(next, got.cluster_count);
}

std::vector<Vec2> clumpy_points(Rng& rng, std::size_t n, double side) {
  // Half uniform, half around a few centres, so clusters, borders and noise all occur.
  std::vector<Vec2> centres(1 + rng.below(6));
  for (Vec2& c : centres) c = {rng.uniform(0, side), rng.uniform(0, side)};
  std::vector<Vec2> pts(n);
  for (Vec2& p : pts) {
    if (rng.uniform01() < 0.5) {
      p = {rng.uniform(0, side), rng.uniform(0, side)};
    } else {
      const Vec2 c = centres[rng.below(centres.size())];
      p = {rng.normal(c.x, side * 0.03), rng.normal(c.y, side * 0.03)};
    }
  }
  return pts;
}

TEST(Dbscan, MatchesBruteForceOverManySeeds) {
  DbscanWorkspace ws;
  DbscanResult got;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const std::vector<Vec2> pts = clumpy_points(rng, rng.below(400), rng.uniform(2.0, 40.0));
    const double eps = rng.uniform(0.2, 2.0);
    const auto min_pts = static_cast<std::uint32_t>(1 + rng.below(6));
    dbscan(pts, {eps, min_pts}, got, ws);
    SCOPED_TRACE(testing::Message() << "seed " << seed << " eps " << eps << " minPts " << min_pts);
    expect_equivalent(pts, eps, got, brute_dbscan(pts, eps, min_pts));
  }
}

TEST(Dbscan, DuplicatePointsAndDenseBlob) {
  Rng rng(3);
  std::vector<Vec2> pts(300, Vec2{1, 1});  // all coincident
  for (int i = 0; i < 300; ++i) pts.push_back({rng.uniform(0, 1.5), rng.uniform(0, 1.5)});
  const DbscanResult got = dbscan(pts, {0.3, 4});
  expect_equivalent(pts, 0.3, got, brute_dbscan(pts, 0.3, 4));
}

TEST(Dbscan, HandMadeChainAndNoise) {
  // eps 0.5 (binary-exact distances, so "<= eps" is tested exactly): 0-1-2 chained at
  // 0.5 m, 3 isolated, 4-5 at 0.25 m, 6 exactly eps from 5 and 0.75 m from 4.
  const std::vector<Vec2> pts = {{0, 0}, {0.5, 0}, {1.0, 0}, {5, 5}, {9, 0}, {9, 0.25}, {9, 0.75}};
  const DbscanResult r = dbscan(pts, {0.5, 2});
  EXPECT_EQ(r.cluster_count, 2);
  EXPECT_EQ(r.labels, (std::vector<std::int32_t>{0, 0, 0, kDbscanNoise, 1, 1, 1}));
  EXPECT_EQ(r.is_core, (std::vector<std::uint8_t>{1, 1, 1, 0, 1, 1, 1}));
  // minPts 3: only point 1 (and 5) has 3 points within eps; 0, 2, 4, 6 are borders.
  const DbscanResult r3 = dbscan(pts, {0.5, 3});
  EXPECT_EQ(r3.is_core, (std::vector<std::uint8_t>{0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(r3.labels, (std::vector<std::int32_t>{0, 0, 0, kDbscanNoise, 1, 1, 1}));
}

TEST(Dbscan, Deterministic) {
  Rng rng(5);
  const std::vector<Vec2> pts = clumpy_points(rng, 2000, 30.0);
  const DbscanResult a = dbscan(pts, {0.751, 2});
  const DbscanResult b = dbscan(pts, {0.751, 2});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.is_core, b.is_core);
}

TEST(Dbscan, EmptyInput) {
  const DbscanResult r = dbscan({}, {1.0, 2});
  EXPECT_TRUE(r.labels.empty());
  EXPECT_EQ(r.cluster_count, 0);
}

}  // namespace
}  // namespace sf
