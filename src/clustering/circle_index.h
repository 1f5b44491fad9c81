#pragma once
// Candidate index over circles of varying radius: each circle is listed in every grid cell
// its bounding box touches (CSR layout), so a point or box query reads only nearby circles.
// Circles appended or grown after the last rebuild go to a short overflow list that every
// query also reports; callers rebuild when changes_since_rebuild() gets large. Queries yield
// candidates only (possibly repeated); the caller tests the exact geometry.
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "clustering/circle.h"
#include "spatial/uniform_grid.h"

namespace sf {

class CircleIndex {
 public:
  /// Indexes circles[i] as index i. The cell size is max(min_cell_m, mean diameter), so a
  /// typical circle touches about four cells.
  void rebuild(std::span<const Circle> circles, double min_cell_m);

  /// Records that circle `index` now has shape `circle` (an appended index is allowed). If it
  /// no longer fits in the cells it was listed under, it moves to the overflow list.
  void note_changed(std::uint32_t index, const Circle& circle);

  /// Calls fn(index) for every circle that may intersect the box [lo, hi]; fn may return
  /// bool, false stops early. Order: cells in ascending order, each in ascending index, then
  /// the overflow list in the order entries were added.
  template <class Fn>
  void for_each_candidate(Vec2 lo, Vec2 hi, Fn&& fn) const {
    if (!circle_count_) return visit_overflow(fn);
    const int x0 = clamp_cell((lo.x - origin_.x) * inv_cell_, cells_x_);
    const int x1 = clamp_cell((hi.x - origin_.x) * inv_cell_, cells_x_);
    const int y0 = clamp_cell((lo.y - origin_.y) * inv_cell_, cells_y_);
    const int y1 = clamp_cell((hi.y - origin_.y) * inv_cell_, cells_y_);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int c = cy * cells_x_ + x0; c <= cy * cells_x_ + x1; ++c) {
        for (std::uint32_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
          if (!call(fn, entries_[e])) return;
        }
      }
    }
    visit_overflow(fn);
  }

  /// Circles moved to the overflow list by note_changed() since the last rebuild.
  std::size_t changes_since_rebuild() const { return changes_; }

 private:
  struct Box {
    Vec2 lo;
    Vec2 hi;
  };
  static Box box_of(const Circle& c) {
    return {c.center - Vec2{c.radius_m, c.radius_m}, c.center + Vec2{c.radius_m, c.radius_m}};
  }
  /// floor(scaled) clamped to [0, cells - 1] (truncation equals floor where it is reached).
  static int clamp_cell(double scaled, int cells) {
    if (!(scaled >= 0.0)) return 0;  // also catches NaN
    if (scaled >= static_cast<double>(cells - 1)) return cells - 1;
    return static_cast<int>(scaled);
  }
  void choose_layout(std::span<const Circle> circles, double min_cell_m);

  template <class Fn>
  static bool call(Fn& fn, std::uint32_t index) {
    if constexpr (std::is_same_v<std::invoke_result_t<Fn&, std::uint32_t>, bool>) {
      return fn(index);
    } else {
      fn(index);
      return true;
    }
  }
  template <class Fn>
  void visit_overflow(Fn& fn) const {
    for (const std::uint32_t index : overflow_) {
      if (!call(fn, index)) return;
    }
  }

  Vec2 origin_;
  double inv_cell_ = 1.0;
  int cells_x_ = 1;
  int cells_y_ = 1;
  std::size_t circle_count_ = 0;           ///< circles listed in the cells
  std::vector<std::uint32_t> cell_start_;  ///< CSR offsets (cells + 1)
  std::vector<std::uint32_t> entries_;     ///< circle indices per cell
  std::vector<Box> indexed_box_;           ///< box each listed circle was indexed with
  std::vector<std::uint8_t> in_overflow_;  ///< per index: already on the overflow list
  std::vector<std::uint32_t> overflow_;
  std::vector<std::uint32_t> cursor_;  ///< build scratch
  std::size_t changes_ = 0;
};

}  // namespace sf
