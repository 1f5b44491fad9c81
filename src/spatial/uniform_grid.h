#pragma once
// Uniform-grid spatial index over 2-D points, shaped like nanoflann: the caller owns the
// points and passes them to rebuild(); the grid keeps a cell-ordered copy of the positions
// (CSR layout: cell_start + indices) so queries walk contiguous memory. Rebuilds reuse
// capacity: after the first build of a given size no allocation happens.
//
// Determinism: every query visits matching points in ascending cell index (row-major,
// cell = cy * cells_x + cx) and, inside a cell, in ascending point index (insertion order).
// remove() keeps that order. Results never depend on anything but the inputs.
//
// Points outside `bounds` are clamped into the border cells, so they are still found;
// only the query cost near the border grows if many points lie outside.
#include <cmath>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "core/vec2.h"

namespace sf {

/// Axis-aligned box in metres; `min` is the lower-left corner.
struct GridBounds {
  Vec2 min;
  Vec2 max;
};

/// The bounding box of `points` (a zero box at the origin if empty).
GridBounds bounds_of(std::span<const Vec2> points);

/// Inclusive range of cells [x0, x1] x [y0, y1] touched by a query.
struct CellRange {
  int x0 = 0;
  int x1 = -1;
  int y0 = 0;
  int y1 = -1;
};

class UniformGrid {
 public:
  using Index = std::uint32_t;
  /// Upper bound on cells; a finer requested cell size is coarsened to respect it.
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 21;

  /// Indexes `points` (index i = points[i]) in square cells of `cell_size_m` (> 0; a
  /// non-positive or non-finite size gives one cell) laid over `bounds`. Clears removals.
  void rebuild(std::span<const Vec2> points, double cell_size_m, GridBounds bounds);

  /// Marks point `index` dead: later queries skip it. Costs O(points in its cell).
  /// Removing an already removed or unknown index does nothing.
  void remove(Index index);
  bool contains(Index index) const {
    return index < slot_of_index_.size() && slot_of_index_[index] != kDeadSlot;
  }

  /// Calls fn(index) for every live point with distance_sq(point, p) <= radius_m^2, in the
  /// documented order. fn may return bool: false stops the query early.
  template <class Fn>
  void for_each_within(Vec2 p, double radius_m, Fn&& fn) const {
    const double radius_sq = radius_m * radius_m;
    visit_slots(cell_range(p, radius_m), [&](std::uint32_t slot) {
      if (distance_sq(sorted_points_[slot], p) > radius_sq) return true;
      return invoke(fn, indices_[slot]);
    });
  }

  /// Like for_each_within but without the distance test: every live point in the cells the
  /// query square [p - r, p + r] touches (a superset of the points within r).
  template <class Fn>
  void for_each_candidate(Vec2 p, double radius_m, Fn&& fn) const {
    visit_slots(cell_range(p, radius_m),
                [&](std::uint32_t slot) { return invoke(fn, indices_[slot]); });
  }

  /// Number of live points within radius_m of p (inclusive).
  std::size_t count_within(Vec2 p, double radius_m) const;

  // Low-level access for algorithms that work cell by cell (DBSCAN).
  CellRange cell_range(Vec2 p, double radius_m) const {
    if (!(radius_m >= 0.0)) return {};  // empty range for negative or NaN radii
    return {cell_x(p.x - radius_m), cell_x(p.x + radius_m), cell_y(p.y - radius_m),
            cell_y(p.y + radius_m)};
  }
  int cell_of(Vec2 p) const { return cell_y(p.y) * cells_x_ + cell_x(p.x); }
  int cells_x() const { return cells_x_; }
  int cell_count() const { return cells_x_ * cells_y_; }
  double cell_size_m() const { return cell_size_m_; }
  // Slots: points stored in cell order. Cell c's live points are the slots
  // [cell_begin(c), cell_end(c)); without removals the cells of one row are contiguous
  // (cell_end(c) == cell_begin(c + 1)), so a row of cells is one slot range.
  std::uint32_t cell_begin(int cell) const { return cell_start_[cell]; }
  std::uint32_t cell_end(int cell) const { return cell_end_[cell]; }
  std::span<const Vec2> slot_points() const { return sorted_points_; }
  std::span<const Index> slot_indices() const { return indices_; }
  /// Slot of a live point index.
  std::uint32_t slot_of(Index index) const { return slot_of_index_[index]; }
  bool has_removals() const { return live_count_ != slot_of_index_.size(); }
  /// Points given to the last rebuild (live or removed).
  std::size_t size() const { return slot_of_index_.size(); }
  std::size_t live_count() const { return live_count_; }

 private:
  static constexpr std::uint32_t kDeadSlot = 0xFFFFFFFFu;

  int cell_x(double x) const { return clamp_cell((x - bounds_.min.x) * inv_cell_, cells_x_); }
  int cell_y(double y) const { return clamp_cell((y - bounds_.min.y) * inv_cell_, cells_y_); }
  /// floor(scaled) clamped to [0, cells - 1]; truncation equals floor for the values that
  /// reach the cast, which avoids a libm call on baseline x86-64.
  static int clamp_cell(double scaled, int cells) {
    if (!(scaled >= 0.0)) return 0;  // also catches NaN
    if (scaled >= static_cast<double>(cells - 1)) return cells - 1;
    return static_cast<int>(scaled);
  }
  void choose_layout(double cell_size_m, GridBounds bounds);

  template <class Fn>
  static bool invoke(Fn& fn, Index index) {
    if constexpr (std::is_same_v<std::invoke_result_t<Fn&, Index>, bool>) {
      return fn(index);
    } else {
      fn(index);
      return true;
    }
  }

  /// Calls slot_fn(slot) over the live slots of the range; stops when it returns false.
  template <class SlotFn>
  void visit_slots(CellRange r, SlotFn&& slot_fn) const {
    const bool contiguous_rows = !has_removals();
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      const int row = cy * cells_x_;
      if (contiguous_rows) {  // one slot range per row of cells
        for (std::uint32_t s = cell_start_[row + r.x0], e = cell_start_[row + r.x1 + 1]; s < e;
             ++s) {
          if (!slot_fn(s)) return;
        }
        continue;
      }
      for (int c = row + r.x0; c <= row + r.x1; ++c) {
        for (std::uint32_t s = cell_start_[c], e = cell_end_[c]; s < e; ++s) {
          if (!slot_fn(s)) return;
        }
      }
    }
  }

  GridBounds bounds_{};
  double cell_size_m_ = 1.0;
  double inv_cell_ = 1.0;
  int cells_x_ = 1;
  int cells_y_ = 1;
  std::size_t live_count_ = 0;
  std::vector<std::uint32_t> cell_start_;     ///< first slot of each cell (cell_count + 1)
  std::vector<std::uint32_t> cell_end_;       ///< one past the last live slot of each cell
  std::vector<Index> indices_;                ///< point index per slot
  std::vector<Vec2> sorted_points_;           ///< position per slot
  std::vector<std::uint32_t> slot_of_index_;  ///< slot per point index, kDeadSlot if removed
  std::vector<std::uint32_t> cell_of_index_;  ///< cell per point index (build scratch too)
};

}  // namespace sf
