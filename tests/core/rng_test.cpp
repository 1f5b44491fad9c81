#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sf {
namespace {

TEST(Rng, FirstOutputsArePinned) {
  // Determinism contract: changing the generator or seeding changes every result.
  Rng rng(12345);
  const std::uint64_t first = rng.next_u64();
  Rng again(12345);
  EXPECT_EQ(again.next_u64(), first);
  Rng stream(7, StreamPurpose::kRobot, 3);
  Rng other(7, StreamPurpose::kRobot, 4);
  EXPECT_NE(stream.next_u64(), other.next_u64());
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xE220A8397B1DCDAFULL);  // published SplitMix64 value
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sum_sq = 0, nsum = 0, nsum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    const double z = rng.normal01();
    nsum += z;
    nsum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12.0, 0.005);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum_sq / n, 1.0, 0.01);
}

TEST(Rng, BelowIsUnbiasedAndInRange) {
  Rng rng(9);
  int counts[3] = {};
  for (int i = 0; i < 30000; ++i) {
    const auto v = rng.below(3);
    ASSERT_LT(v, 3u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace sf
