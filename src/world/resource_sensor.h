#pragma once
// Ground-truth resource sensing over the grid of resources still on the floor, as CPFA-ARGoS
// scans its global food list.
#include <cstdint>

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

}  // namespace sf
