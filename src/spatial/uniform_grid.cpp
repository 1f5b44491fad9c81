#include "spatial/uniform_grid.h"

#include <algorithm>

namespace sf {

GridBounds bounds_of(std::span<const Vec2> points) {
  if (points.empty()) return {};
  GridBounds b{points[0], points[0]};
  for (const Vec2 p : points) {
    b.min.x = std::min(b.min.x, p.x);
    b.min.y = std::min(b.min.y, p.y);
    b.max.x = std::max(b.max.x, p.x);
    b.max.y = std::max(b.max.y, p.y);
  }
  return b;
}

namespace {

/// Cells needed to cover `extent_m`, at least 1; saturates instead of overflowing.
std::int64_t cells_along(double extent_m, double cell_size_m) {
  const double n = std::ceil(extent_m / cell_size_m);
  if (!(n >= 1.0)) return 1;
  if (n > static_cast<double>(UniformGrid::kMaxCells)) return UniformGrid::kMaxCells;
  return static_cast<std::int64_t>(n);
}

}  // namespace

void UniformGrid::choose_layout(double cell_size_m, GridBounds bounds) {
  bounds_ = bounds;
  const double extent_x = bounds.max.x - bounds.min.x;
  const double extent_y = bounds.max.y - bounds.min.y;
  const bool finite_box = std::isfinite(extent_x) && std::isfinite(extent_y) &&
                          std::isfinite(bounds.min.x) && std::isfinite(bounds.min.y);
  if (!finite_box) bounds_ = {};
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m) || !finite_box) {
    // One cell: every point lands in it, queries stay correct.
    cell_size_m = std::max({extent_x, extent_y, 1.0});
    if (!std::isfinite(cell_size_m)) cell_size_m = 1.0;
  }
  std::int64_t nx = cells_along(extent_x, cell_size_m);
  std::int64_t ny = cells_along(extent_y, cell_size_m);
  while (nx * ny > kMaxCells) {  // coarsen: doubling the cell quarters the count
    cell_size_m *= 2.0;
    nx = cells_along(extent_x, cell_size_m);
    ny = cells_along(extent_y, cell_size_m);
  }
  cell_size_m_ = cell_size_m;
  inv_cell_ = 1.0 / cell_size_m;
  cells_x_ = static_cast<int>(nx);
  cells_y_ = static_cast<int>(ny);
}

void UniformGrid::rebuild(std::span<const Vec2> points, double cell_size_m, GridBounds bounds) {
  choose_layout(cell_size_m, bounds);
  const auto n = static_cast<std::uint32_t>(points.size());
  const auto cells = static_cast<std::size_t>(cell_count());
  cell_start_.assign(cells + 1, 0);
  cell_of_index_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>(cell_of(points[i]));
    cell_of_index_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // cell_end_ doubles as the fill cursor; after the fill it is one past each cell's last slot.
  cell_end_.assign(cell_start_.begin(), cell_start_.end() - 1);
  indices_.resize(n);
  sorted_points_.resize(n);
  slot_of_index_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t slot = cell_end_[cell_of_index_[i]]++;
    indices_[slot] = i;
    sorted_points_[slot] = points[i];
    slot_of_index_[i] = slot;
  }
  live_count_ = n;
}

void UniformGrid::remove(Index index) {
  if (!contains(index)) return;
  const std::uint32_t cell = cell_of_index_[index];
  const std::uint32_t end = cell_end_[cell];
  // Shift the rest of the cell left by one: keeps ascending index order inside the cell.
  for (std::uint32_t s = slot_of_index_[index]; s + 1 < end; ++s) {
    indices_[s] = indices_[s + 1];
    sorted_points_[s] = sorted_points_[s + 1];
    slot_of_index_[indices_[s]] = s;
  }
  cell_end_[cell] = end - 1;
  slot_of_index_[index] = kDeadSlot;
  --live_count_;
}

std::size_t UniformGrid::count_within(Vec2 p, double radius_m) const {
  std::size_t count = 0;
  for_each_within(p, radius_m, [&](Index) { ++count; });
  return count;
}

}  // namespace sf
