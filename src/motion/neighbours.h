#pragma once
// Robot pairs closer than a radius, found once per tick through the uniform grid and shared
// by contact resolution and proximity sensing (each would otherwise query the grid itself).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/vec2.h"
#include "spatial/uniform_grid.h"

namespace sf {

class NeighbourList {
 public:
  using Pair = std::pair<std::uint32_t, std::uint32_t>;

  /// Every pair (i < j) with distance <= radius_m, in ascending (i, j) order. `grid` must
  /// index `positions`. No allocation once capacities have grown.
  void build(std::span<const Vec2> positions, const UniformGrid& grid, double radius_m);
  /// The same list by sort-and-sweep along x (robots stay nearly sorted from tick to tick, so
  /// the insertion sort is linear): cheaper than re-indexing a grid for a few dozen robots.
  void build_sweep(std::span<const Vec2> positions, double radius_m);

  std::span<const Pair> pairs() const { return pairs_; }
  /// Neighbours of robot i (both directions), ascending.
  std::span<const std::uint32_t> of(std::uint32_t i) const {
    return {adjacency_.data() + start_[i], start_[i + 1] - start_[i]};
  }

 private:
  void build_adjacency(std::uint32_t robots);
  std::vector<Pair> pairs_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> adjacency_;
  std::vector<std::uint32_t> cursor_;
  std::vector<std::uint32_t> x_order_;  ///< robot ids by x, kept between builds
};

}  // namespace sf
