#pragma once
// Ground-truth resource sensing over the grid of resources still on the floor, as CPFA-ARGoS
// scans its global food list, and the view of it one robot's controller gets (ResourceScan).
#include <cstdint>

#include "core/rng.h"
#include "core/vec2.h"
#include "spatial/uniform_grid.h"

namespace sf {

class ResourceSensor {
 public:
  explicit ResourceSensor(const UniformGrid& grid) : grid_(grid) {}
  /// Lowest resource index within radius of p that is still on the floor, or -1.
  std::int32_t first_within(Vec2 p, double radius_m) const {
    std::int32_t best = -1;
    grid_.for_each_within(p, radius_m, [&](std::uint32_t index) {
      if (best < 0 || static_cast<std::int32_t>(index) < best)
        best = static_cast<std::int32_t>(index);
    });
    return best;
  }
  /// Resources on the floor within radius of p, not counting `excluded`.
  std::int64_t count_within(Vec2 p, double radius_m, std::int32_t excluded = -1) const {
    std::int64_t count = 0;
    grid_.for_each_within(p, radius_m, [&](std::uint32_t index) {
      if (static_cast<std::int32_t>(index) != excluded) ++count;
    });
    return count;
  }

 private:
  const UniformGrid& grid_;
};

/// One robot's resource sensor for one controller step: it answers around where the robot
/// is (its true position, which the controller never sees: with noise.position_sigma_m > 0 its
/// Perception::position is a noisy reading), and with noise.detection_miss_probability > 0 a
/// scan that would find a resource finds nothing with that probability.
class ResourceScan {
 public:
  ResourceScan() = default;
  ResourceScan(const ResourceSensor& sensor, Vec2 true_position, Rng* miss_rng = nullptr,
               double miss_probability = 0.0)
      : sensor_(&sensor),
        at_(true_position),
        miss_rng_(miss_rng),
        miss_probability_(miss_probability) {}

  /// Lowest resource index within radius of the robot still on the floor, or -1 (or -1 for a
  /// missed detection: one draw per scan that finds something, only with a miss stream).
  std::int32_t first_within(double radius_m) const {
    const std::int32_t found = sensor_->first_within(at_, radius_m);
    if (found >= 0 && miss_rng_ && miss_rng_->uniform01() < miss_probability_) return -1;
    return found;
  }
  /// Resources on the floor within radius of the robot, not counting `excluded` (exact: the
  /// density count CPFA makes at a pickup).
  std::int64_t count_within(double radius_m, std::int32_t excluded = -1) const {
    return sensor_->count_within(at_, radius_m, excluded);
  }

 private:
  const ResourceSensor* sensor_ = nullptr;
  Vec2 at_;
  Rng* miss_rng_ = nullptr;  ///< the robot's detection-noise stream, or null (no misses)
  double miss_probability_ = 0.0;
};

}  // namespace sf
