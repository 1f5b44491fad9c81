#include "fidelity/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sf {
namespace {

TEST(Statistics, QuartilesInterpolateLikeNumpy) {
  const Quartiles q = quartiles({4, 1, 3, 2});  // numpy: 1.75, 2.5, 3.25
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q3, 3.25);
}

TEST(Statistics, MannWhitneyMatchesHandComputation) {
  // U = 0; mean 4.5; variance 3*3/12*7 = 5.25; z = (4.5 - 0.5)/sqrt(5.25) = 1.7457.
  const MannWhitney r = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_NEAR(r.z, 4.0 / std::sqrt(5.25), 1e-12);
  EXPECT_NEAR(r.p_two_sided, std::erfc(r.z / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(r.p_two_sided, 0.0809, 1e-4);  // scipy.stats.mannwhitneyu(..., method="asymptotic")
}

TEST(Statistics, MannWhitneyHandlesTies) {
  // Pooled {1, 2, 2, 2}: ranks 1, 3, 3, 3; rank sum of a = 1 + 3 = 4, so U = 4 - 3 = 1.
  const MannWhitney r = mann_whitney_u({1, 2}, {2, 2});
  EXPECT_DOUBLE_EQ(r.u, 1.0);
  const MannWhitney same = mann_whitney_u({5, 6, 7}, {5, 6, 7});
  EXPECT_DOUBLE_EQ(same.p_two_sided, 1.0);
}

}  // namespace
}  // namespace sf
