#include "core/angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/rng.h"

namespace sf {
namespace {

/// The definition wrap_pi must reproduce bit for bit.
double wrap_pi_by_fmod(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - kPi;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Angle, WrapPiEqualsTheFmodDefinitionBitForBit) {
  Rng rng(21);
  for (int i = 0; i < 2000000; ++i) {
    const double scale = i % 3 == 0 ? 4.0 * kPi : (i % 3 == 1 ? 40.0 : 1e6);
    const double a = rng.uniform(-scale, scale);
    ASSERT_TRUE(same_bits(wrap_pi(a), wrap_pi_by_fmod(a))) << a;
  }
  // The edges of the fast range and of (-pi, pi].
  for (const double a : {-3.0 * kPi, -kPi, -0.0, 0.0, kPi, 3.0 * kPi, 2.0 * kTwoPi - kPi,
                         std::nextafter(3.0 * kPi, 0.0), std::nextafter(-3.0 * kPi, 0.0), 1e300}) {
    EXPECT_TRUE(same_bits(wrap_pi(a), wrap_pi_by_fmod(a))) << a;
  }
  EXPECT_EQ(wrap_pi(kPi), kPi);  // pi stays, -pi maps to pi
  EXPECT_EQ(wrap_pi(-kPi), kPi);
}

}  // namespace
}  // namespace sf
