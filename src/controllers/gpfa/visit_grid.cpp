#include "controllers/gpfa/visit_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace sf {

namespace {

/// Keeps clamped grid coordinates strictly inside the last cell.
constexpr double kInsideCell = 1e-9;

}  // namespace

VisitGrid::VisitGrid(const GridGeometry& geometry)
    : geometry_(geometry),
      cols_(geometry.cols),
      cell_m_(geometry.cell_m),
      origin_(geometry.origin),
      visits_(static_cast<size_t>(cols_) * static_cast<size_t>(cols_), 0),
      stamp_(visits_.size(), 0),
      tally_stamp_(visits_.size(), 0),
      tally_(visits_.size(), 0) {}

VisitGrid::GridPoint VisitGrid::to_grid(Vec2 p) const {
  const double hi = static_cast<double>(cols_) - kInsideCell;
  return {std::clamp((p.x - origin_.x) / cell_m_, 0.0, hi),
          std::clamp((p.y - origin_.y) / cell_m_, 0.0, hi)};
}

void VisitGrid::count(int col, int row, std::int32_t& counted) {
  const auto index = static_cast<size_t>(row * cols_ + col);
  if (stamp_[index] == report_) return;
  stamp_[index] = report_;
  if (visits_[index]++ == 0) ++cells_visited_;
  ++counted;
}

/// Cells crossed by the segment a-b, in order (Amanatides & Woo): at each step move into the
/// column or row whose boundary the segment reaches first.
void VisitGrid::add_segment(GridPoint a, GridPoint b, std::int32_t& counted) {
  int col = static_cast<int>(a.x), row = static_cast<int>(a.y);
  const int end_col = static_cast<int>(b.x), end_row = static_cast<int>(b.y);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int step_col = dx > 0 ? 1 : -1, step_row = dy > 0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kNever;
  const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kNever;
  double next_x = dx != 0.0 ? ((dx > 0 ? col + 1 : col) - a.x) / dx : kNever;
  double next_y = dy != 0.0 ? ((dy > 0 ? row + 1 : row) - a.y) / dy : kNever;
  const int steps = std::abs(end_col - col) + std::abs(end_row - row);
  count(col, row, counted);
  for (int n = 0; n < steps; ++n) {
    // Rounding can make one axis look due when it has no step left: take the other one.
    const bool along_x = row == end_row || (next_x < next_y && col != end_col);
    if (along_x) {
      col += step_col;
      next_x += delta_x;
    } else {
      row += step_row;
      next_y += delta_y;
    }
    count(col, row, counted);
  }
}

std::int32_t VisitGrid::add_trajectory(std::span<const Vec2> points) {
  std::int32_t counted = 0;
  if (points.empty()) return 0;
  ++report_;
  GridPoint previous = to_grid(points[0]);
  count(static_cast<int>(previous.x), static_cast<int>(previous.y), counted);
  for (size_t k = 1; k < points.size(); ++k) {
    const GridPoint next = to_grid(points[k]);
    add_segment(previous, next, counted);
    previous = next;
  }
  return counted;
}

std::int32_t VisitGrid::add_points(std::span<const Vec2> points, std::int32_t min_points) {
  std::int32_t counted = 0;
  if (points.empty()) return 0;
  ++report_;
  for (const Vec2& p : points) {
    const auto cell = static_cast<size_t>(cell_of(p));
    if (tally_stamp_[cell] != report_) tally_stamp_[cell] = report_, tally_[cell] = 0;
    if (++tally_[cell] >= min_points) {
      const GridPoint g = to_grid(p);
      count(static_cast<int>(g.x), static_cast<int>(g.y), counted);
    }
  }
  return counted;
}

std::int32_t VisitGrid::least_visited_around(std::int32_t cell, Rng& rng) const {
  const int col = cell % cols_, row = cell / cols_;
  return least_visited_in(std::max(0, col - 1), std::min(cols_ - 1, col + 1), std::max(0, row - 1),
                          std::min(cols_ - 1, row + 1), rng);
}

std::int32_t VisitGrid::least_visited(Rng& rng) const {
  return least_visited_in(0, cols_ - 1, 0, cols_ - 1, rng);
}

std::int32_t VisitGrid::least_visited_in(int c0, int c1, int r0, int r1, Rng& rng) const {
  std::int32_t least = std::numeric_limits<std::int32_t>::max();
  std::uint64_t ties = 0;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const std::int32_t v = visits_[static_cast<size_t>(r * cols_ + c)];
      if (v < least) least = v, ties = 0;
      if (v == least) ++ties;
    }
  std::uint64_t pick = ties > 1 ? rng.below(ties) : 0;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c)
      if (visits_[static_cast<size_t>(r * cols_ + c)] == least && pick-- == 0) return r * cols_ + c;
  return r0 * cols_ + c0;  // unreachable: the block holds at least one cell
}

}  // namespace sf
