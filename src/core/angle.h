#pragma once
// Angle helpers. All angles are radians unless a name says _deg.
#include <cmath>
#include <numbers>

namespace sf {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
/// ARGoS's CRadians::RADIANS_TO_DEGREES (180 / pi, rounded once): where swarmforage must round
/// as ARGoS does, it multiplies by this.
inline constexpr double kRadiansToDegrees = 180.0 / kPi;

/// Wraps an angle into (-pi, pi]: fmod(a + pi, 2 pi), shifted. For a + pi in (-2 pi, 4 pi),
/// the common case, fmod's exact remainder is the argument itself or (Sterbenz) the exact
/// difference x - 2 pi, so it is computed without the libm call, to the same bits.
inline double wrap_pi(double a) {
  double x = a + kPi;
  if (x > -kTwoPi && x < 2.0 * kTwoPi) [[likely]] {
    if (x >= kTwoPi) x -= kTwoPi;
  } else {
    x = std::fmod(x, kTwoPi);
  }
  if (x <= 0.0) x += kTwoPi;
  return x - kPi;
}

/// wrap_pi for an angle at most one turn outside (-pi, pi], without fmod.
inline double wrap_pi_near(double a) {
  if (a > kPi) return a - kTwoPi;
  if (a <= -kPi) return a + kTwoPi;
  return a;
}

/// Wraps an angle into [0, 2 pi).
inline double wrap_two_pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a;
}

}  // namespace sf
