#pragma once
// Deterministic random streams. Each purpose (layout, robot i, nest, ...) gets its own
// stream whose seed is SplitMix64-mixed from (root seed, purpose, index), so adding a
// robot or a draw in one place never shifts another stream. Our own uniform/normal
// mappings: std:: distributions differ between standard libraries.
#include <cmath>
#include <cstdint>

#include "core/angle.h"

namespace sf {

constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Combines values into one well-mixed 64-bit seed (order matters).
constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t s = a ^ (b * 0xD1B54A32D192ED03ULL + 0x8CB92BA72F3D8DD7ULL);
  return splitmix64(s);
}
constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return mix_seed(mix_seed(a, b), c);
}

/// What a stream is for. Values are part of the determinism contract: never renumber.
enum class StreamPurpose : std::uint64_t {
  kLayout = 1,             ///< resource placement
  kRobot = 2,              ///< one stream per robot controller (index = robot id)
  kNest = 3,               ///< nest-side decisions (candidate targets, tie breaks)
  kPlacement = 4,          ///< robot start placement
  kMotion = 5,             ///< destination noise etc.
  kEvolve = 6,             ///< genetic algorithm of `swarmforage evolve` (operators, trial seeds)
  kLocalisationNoise = 7,  ///< noise.position_sigma_m, heading_sigma_rad (index = robot id)
  kMotionError = 8,        ///< noise.drive/turn_error_sigma, wheel_slip_sigma (index = robot id)
  kProximityNoise = 9,     ///< noise.proximity_sigma, proximity_miss_probability (robot id)
  kDetectionNoise = 10,    ///< noise.detection_miss_probability (index = robot id)
  kFailure = 11,  ///< robot failure times (index = robot id; the schedule: world/failures.h)
};

__extension__ typedef unsigned __int128 Uint128;  // GCC/Clang extension, for Lemire's method

/// xoshiro256** seeded through SplitMix64.
class Rng {
 public:
  Rng() : Rng(0) {}
  explicit Rng(std::uint64_t seed) {
    for (auto& word : s_) word = splitmix64(seed);
  }
  Rng(std::uint64_t root_seed, StreamPurpose purpose, std::uint64_t index = 0)
      : Rng(mix_seed(root_seed, static_cast<std::uint64_t>(purpose), index)) {}

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  /// Uniform integer in [0, n), n > 0, without modulo bias (Lemire).
  std::uint64_t below(std::uint64_t n) {
    Uint128 m = static_cast<Uint128>(next_u64()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<Uint128>(next_u64()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  /// Standard normal by the Box–Muller transform (one value per call, no cached spare,
  /// so the stream position depends only on the number of calls).
  double normal01() {
    double u1 = uniform01();
    while (u1 <= 0.0) u1 = uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }
  double normal(double mean, double stdev) { return mean + stdev * normal01(); }

  /// Exponential with the given rate.
  double exponential(double rate) {
    double u = uniform01();
    while (u <= 0.0) u = uniform01();
    return -std::log(u) / rate;
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace sf
