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

/// Per robot, the robots within a radius (ascending), filtered each tick from a wider
/// NeighbourList such as a Verlet list: a robot's list is a slice of one fixed table, so a
/// build allocates nothing and costs one pass over the pairs. A robot with more than
/// kCapacity such neighbours (a transient pile-up) gets its whole wider list instead, which
/// users filter by distance anyway.
class ReachLists {
 public:
  static constexpr std::uint32_t kCapacity = 12;

  /// Returns the number of pairs closer than sqrt(touching_sq_m2) (telemetry: touching pairs).
  /// With `close` given, also lists there (ascending) the pairs closer than
  /// sqrt(close_sq_m2): those that may touch within the next tick.
  std::uint32_t build(const NeighbourList& wider, std::span<const Vec2> positions,
                      double radius_sq_m2, double touching_sq_m2,
                      std::vector<NeighbourList::Pair>* close = nullptr, double close_sq_m2 = 0.0);
  bool any(std::uint32_t i) const { return count_[i] != 0; }
  /// Robots within the radius of i, ascending (or, past kCapacity, all of wider.of(i)).
  std::span<const std::uint32_t> of(std::uint32_t i, const NeighbourList& wider) const {
    if (count_[i] > kCapacity) [[unlikely]]
      return wider.of(i);
    return {ids_.data() + i * kStride, count_[i]};
  }

 private:
  static constexpr std::uint32_t kStride = kCapacity + 1;  ///< kCapacity slots and a spare
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> ids_;  ///< kStride slots per robot
};

}  // namespace sf
