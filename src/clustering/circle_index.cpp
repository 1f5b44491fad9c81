#include "clustering/circle_index.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

/// A circle whose box spans more cells than this stays on the overflow list instead.
constexpr std::int64_t kMaxCellsPerCircle = 64;
/// Cell budget: at most this many cells per circle (plus a small floor).
constexpr std::int64_t kCellsPerCircle = 4;
constexpr std::int64_t kMinCellBudget = 64;

std::int64_t cells_along(double extent_m, double cell_m) {
  const double n = std::floor(extent_m / cell_m) + 1.0;
  if (!(n >= 1.0)) return 1;
  return static_cast<std::int64_t>(std::min(n, 1.0e9));
}

}  // namespace

void CircleIndex::choose_layout(std::span<const Circle> circles, double min_cell_m) {
  Box bounds = box_of(circles[0]);
  double diameter_sum = 0.0;
  for (const Circle& c : circles) {
    const Box b = box_of(c);
    bounds.lo = {std::min(bounds.lo.x, b.lo.x), std::min(bounds.lo.y, b.lo.y)};
    bounds.hi = {std::max(bounds.hi.x, b.hi.x), std::max(bounds.hi.y, b.hi.y)};
    diameter_sum += 2.0 * c.radius_m;
  }
  double cell_m = std::max(min_cell_m, diameter_sum / static_cast<double>(circles.size()));
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) cell_m = 1.0;
  const std::int64_t budget =
      std::max(kMinCellBudget, kCellsPerCircle * static_cast<std::int64_t>(circles.size()));
  const double extent_x = bounds.hi.x - bounds.lo.x;
  const double extent_y = bounds.hi.y - bounds.lo.y;
  while (cells_along(extent_x, cell_m) * cells_along(extent_y, cell_m) > budget) cell_m *= 2.0;
  origin_ = std::isfinite(bounds.lo.x) && std::isfinite(bounds.lo.y) ? bounds.lo : Vec2{};
  inv_cell_ = 1.0 / cell_m;
  cells_x_ = static_cast<int>(cells_along(extent_x, cell_m));
  cells_y_ = static_cast<int>(cells_along(extent_y, cell_m));
}

void CircleIndex::rebuild(std::span<const Circle> circles, double min_cell_m) {
  overflow_.clear();
  changes_ = 0;
  in_overflow_.assign(circles.size(), 0);
  circle_count_ = circles.size();
  indexed_box_.resize(circles.size());
  if (circles.empty()) return;
  choose_layout(circles, min_cell_m);
  const auto cells = static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_);
  cell_start_.assign(cells + 1, 0);
  // Two passes over each circle's cell rectangle: count, then fill (CSR).
  auto for_cells = [&](const Box& b, auto&& visit) {
    const int x0 = clamp_cell((b.lo.x - origin_.x) * inv_cell_, cells_x_);
    const int x1 = clamp_cell((b.hi.x - origin_.x) * inv_cell_, cells_x_);
    const int y0 = clamp_cell((b.lo.y - origin_.y) * inv_cell_, cells_y_);
    const int y1 = clamp_cell((b.hi.y - origin_.y) * inv_cell_, cells_y_);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) visit(static_cast<std::size_t>(cy * cells_x_ + cx));
    }
    return std::int64_t{x1 - x0 + 1} * (y1 - y0 + 1);
  };
  for (std::uint32_t i = 0; i < circles.size(); ++i) {
    indexed_box_[i] = box_of(circles[i]);
    std::int64_t covered = 0;
    for_cells(indexed_box_[i], [&](std::size_t) { ++covered; });
    if (covered > kMaxCellsPerCircle) {
      in_overflow_[i] = 1;
      overflow_.push_back(i);
      continue;
    }
    for_cells(indexed_box_[i], [&](std::size_t c) { ++cell_start_[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  entries_.resize(cell_start_[cells]);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < circles.size(); ++i) {
    if (in_overflow_[i]) continue;
    for_cells(indexed_box_[i], [&](std::size_t c) { entries_[cursor_[c]++] = i; });
  }
}

void CircleIndex::note_changed(std::uint32_t index, const Circle& circle) {
  if (index >= in_overflow_.size()) in_overflow_.resize(index + 1, 0);
  if (in_overflow_[index]) return;
  if (index < circle_count_) {
    const Box now = box_of(circle);
    const Box& was = indexed_box_[index];
    const bool fits = now.lo.x >= was.lo.x && now.lo.y >= was.lo.y && now.hi.x <= was.hi.x &&
                      now.hi.y <= was.hi.y;
    if (fits) return;
  }
  in_overflow_[index] = 1;
  overflow_.push_back(index);
  ++changes_;
}

}  // namespace sf
