#include "motion/neighbours.h"

#include <algorithm>
#include <numeric>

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

void NeighbourList::build_sweep(std::span<const Vec2> positions, double radius_m) {
  const auto n = static_cast<std::uint32_t>(positions.size());
  const double radius_sq = radius_m * radius_m;
  if (x_order_.size() != n) {
    x_order_.resize(n);
    std::iota(x_order_.begin(), x_order_.end(), 0u);
  }
  for (std::uint32_t a = 1; a < n; ++a) {  // insertion sort: O(n) when nearly sorted
    const std::uint32_t id = x_order_[a];
    const double x = positions[id].x;
    std::uint32_t b = a;
    for (; b > 0 && positions[x_order_[b - 1]].x > x; --b) x_order_[b] = x_order_[b - 1];
    x_order_[b] = id;
  }
  pairs_.clear();
  for (std::uint32_t a = 0; a < n; ++a) {
    const Vec2 p = positions[x_order_[a]];
    for (std::uint32_t b = a + 1; b < n; ++b) {
      const Vec2 q = positions[x_order_[b]];
      if (q.x - p.x > radius_m) break;
      if (distance_sq(p, q) <= radius_sq)
        pairs_.emplace_back(std::min(x_order_[a], x_order_[b]), std::max(x_order_[a], x_order_[b]));
    }
  }
  std::sort(pairs_.begin(), pairs_.end());  // the documented (i, j) order
  build_adjacency(n);
}

std::uint32_t ReachLists::build(const NeighbourList& wider, std::span<const Vec2> positions,
                                double radius_sq_m2, double touching_sq_m2,
                                std::vector<NeighbourList::Pair>* close, double close_sq_m2) {
  const auto n = static_cast<std::uint32_t>(positions.size());
  count_.assign(n, 0);
  ids_.resize(static_cast<std::size_t>(n) * kStride);
  // Pairs come sorted by (i, j), so appending in pair order leaves every list ascending: a
  // robot r meets its smaller neighbours in the blocks of pairs (i, r) before its own block.
  // Branch-free: always write, advance only when within reach. A full list writes into its
  // spare slot, past the kCapacity kept ones.
  const auto append = [&](std::uint32_t robot, std::uint32_t other, std::uint32_t within) {
    ids_[robot * kStride + std::min(count_[robot], kCapacity)] = other;
    count_[robot] += within;
  };
  std::uint32_t touching = 0;
  if (close) close->clear();
  for (const auto& [i, j] : wider.pairs()) {
    const double d_sq = distance_sq(positions[i], positions[j]);
    const auto within = static_cast<std::uint32_t>(d_sq <= radius_sq_m2);
    touching += static_cast<std::uint32_t>(d_sq < touching_sq_m2);
    append(i, j, within);
    append(j, i, within);
    if (close && d_sq < close_sq_m2) [[unlikely]]
      close->emplace_back(i, j);
  }
  return touching;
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
