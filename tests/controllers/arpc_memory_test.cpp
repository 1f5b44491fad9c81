// The robot's repulsive-pheromone memory: alpha spacing, ring-buffer overwrite of the lambda
// recorded points, chronological reporting, unbounded mode (the authors' code).
#include <gtest/gtest.h>

#include <vector>

#include "controllers/arpc/repulsive_memory.h"

namespace sf {
namespace {

std::vector<Vec2> held(const RepulsiveMemory& m) {
  const auto [first, second] = m.chronological();
  std::vector<Vec2> all(first.begin(), first.end());
  all.insert(all.end(), second.begin(), second.end());
  return all;
}

TEST(RepulsiveMemory, RecordsOnlyPointsAtLeastAlphaFromEveryHeldPoint) {
  RepulsiveMemory m;
  m.configure(10);
  EXPECT_TRUE(m.record({0, 0}, 0.75));
  EXPECT_FALSE(m.record({0.74, 0}, 0.75));     // too close to (0, 0)
  EXPECT_TRUE(m.record({0.75, 0}, 0.75));      // exactly alpha: allowed
  EXPECT_FALSE(m.record({0.375, 0.6}, 0.75));  // 0.708 m from both
  EXPECT_TRUE(m.record({0.375, 0.7}, 0.75));   // 0.794 m from both
  EXPECT_EQ(held(m), (std::vector<Vec2>{{0, 0}, {0.75, 0}, {0.375, 0.7}}));
}

TEST(RepulsiveMemory, FullRingBufferOverwritesTheOldestPoint) {
  RepulsiveMemory m;
  m.configure(3);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(m.record({1.0 * i, 0}, 0.75));
  EXPECT_TRUE(m.full());
  EXPECT_TRUE(m.record({3, 0}, 0.75));  // overwrites (0, 0)
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(held(m), (std::vector<Vec2>{{1, 0}, {2, 0}, {3, 0}}));
  EXPECT_TRUE(m.record({0, 0}, 0.75));  // (0, 0) was forgotten: accepted again
  EXPECT_EQ(held(m), (std::vector<Vec2>{{2, 0}, {3, 0}, {0, 0}}));
  for (int i = 0; i < 7; ++i) ASSERT_TRUE(m.record({10.0 + i, 5}, 0.75));
  EXPECT_EQ(held(m), (std::vector<Vec2>{{14, 5}, {15, 5}, {16, 5}}));  // the last three
  m.clear();
  EXPECT_TRUE(m.empty());
  EXPECT_FALSE(m.full());
  EXPECT_TRUE(m.record({14, 5}, 0.75));
  EXPECT_EQ(held(m), (std::vector<Vec2>{{14, 5}}));
}

TEST(RepulsiveMemory, UnboundedMemoryNeverFills) {
  RepulsiveMemory m;
  m.configure(0);
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(m.record({1.0 * i, 0}, 0.75));
  EXPECT_FALSE(m.full());
  EXPECT_EQ(m.size(), 500u);
  EXPECT_EQ(held(m).front(), Vec2(0, 0));
  EXPECT_EQ(held(m).back(), Vec2(499, 0));
}

TEST(RepulsiveMemory, AnyWithinIsStrict) {
  RepulsiveMemory m;
  m.configure(4);
  m.record({0, 0}, 0.75);
  EXPECT_TRUE(m.any_within({1.49, 0}, 1.5));
  EXPECT_FALSE(m.any_within({1.5, 0}, 1.5));
}

}  // namespace
}  // namespace sf
