#include "motion/neighbours.h"

#include <algorithm>

namespace sf {

void NeighbourList::build(std::span<const Vec2> positions, const UniformGrid& grid,
                          double radius_m) {
  const auto n = static_cast<std::uint32_t>(positions.size());
  const double radius_sq = radius_m * radius_m;
  pairs_.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::size_t first = pairs_.size();
    grid.for_each_within(positions[i], radius_m, [&](std::uint32_t j) {
      if (j > i && distance_sq(positions[i], positions[j]) <= radius_sq) pairs_.emplace_back(i, j);
    });
    std::sort(pairs_.begin() + static_cast<std::ptrdiff_t>(first), pairs_.end());
  }
  build_adjacency(n);
}

void NeighbourList::build_all_pairs(std::span<const Vec2> positions, double radius_m) {
  const auto n = static_cast<std::uint32_t>(positions.size());
  const double radius_sq = radius_m * radius_m;
  pairs_.clear();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (distance_sq(positions[i], positions[j]) <= radius_sq) pairs_.emplace_back(i, j);
  build_adjacency(n);
}

void NeighbourList::build_adjacency(std::uint32_t n) {
  start_.assign(n + 1, 0);
  for (const auto& [i, j] : pairs_) ++start_[i + 1], ++start_[j + 1];
  for (std::uint32_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
  adjacency_.resize(start_[n]);
  cursor_.assign(start_.begin(), start_.end() - 1);
  // Pairs are sorted by i then j, so each list comes out ascending: first the smaller ids
  // (from pairs where this robot is j), then the larger ones.
  for (const auto& [i, j] : pairs_) adjacency_[cursor_[j]++] = i;
  for (const auto& [i, j] : pairs_) adjacency_[cursor_[i]++] = j;
}

}  // namespace sf
