#pragma once
// GPFA's nest-side visit grid: square cells over the arena (gpfa_geometry.h), a visit count per
// cell. Returning robots report the points of their trajectory; a cell gains one visit per report
// if the polyline through them crosses it (add_trajectory) or if it holds enough of them
// (add_points). A new trip goes to the least-visited cell of the whole grid or of the 3x3 block
// around a reference cell, clipped to the grid, ties broken by the nest's stream.
#include <cstdint>
#include <span>
#include <vector>

#include "controllers/gpfa/gpfa_geometry.h"
#include "core/rng.h"
#include "core/vec2.h"

namespace sf {

class VisitGrid {
 public:
  /// Covers the square [-arena/2, arena/2]^2 with ceil(arena / cell) cells per side; the last
  /// row and column may extend past the arena edge.
  VisitGrid(double arena_size_m, double cell_size_m)
      : VisitGrid(make_grid_geometry(arena_size_m, cell_size_m)) {}
  explicit VisitGrid(const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }
  int cols() const { return cols_; }
  int rows() const { return cols_; }
  double cell_size_m() const { return cell_m_; }
  Vec2 origin() const { return origin_; }  ///< lower-left corner of cell 0
  std::int32_t cell_count() const { return cols_ * cols_; }

  /// Cell containing p (points outside the grid go to the nearest cell). Row-major index.
  std::int32_t cell_of(Vec2 p) const { return geometry_.cell_of(p); }
  Vec2 centre_of(std::int32_t cell) const { return geometry_.centre_of(cell); }
  std::int32_t visits(std::int32_t cell) const { return visits_[static_cast<size_t>(cell)]; }
  const std::vector<std::int32_t>& counts() const { return visits_; }

  /// One visit to every cell the polyline through `points` crosses (each cell once per call).
  /// A single point counts its cell; points outside the grid are first moved to its nearest
  /// point. Returns the number of cells counted.
  std::int32_t add_trajectory(std::span<const Vec2> points);
  /// One visit to every cell holding at least `min_points` of `points` (each cell once per call).
  /// Returns the number of cells counted.
  std::int32_t add_points(std::span<const Vec2> points, std::int32_t min_points);
  /// The least-visited cell of the 3x3 block around `cell`, clipped to the grid; among equal
  /// counts one is drawn uniformly from `rng` (a draw only when there is a tie).
  std::int32_t least_visited_around(std::int32_t cell, Rng& rng) const;
  /// The least-visited cell of the whole grid, ties drawn the same way.
  std::int32_t least_visited(Rng& rng) const;

  /// Cells with at least one visit.
  std::int32_t cells_visited() const { return cells_visited_; }

 private:
  struct GridPoint {
    double x, y;  ///< in cell units from the origin, clamped into the grid
  };
  GridPoint to_grid(Vec2 p) const;
  void count(int col, int row, std::int32_t& counted);
  void add_segment(GridPoint a, GridPoint b, std::int32_t& counted);

  std::int32_t least_visited_in(int c0, int c1, int r0, int r1, Rng& rng) const;

  GridGeometry geometry_;
  int cols_;
  double cell_m_;
  Vec2 origin_;
  std::vector<std::int32_t> visits_;
  std::vector<std::uint32_t> stamp_;        ///< per cell: the report that last counted it
  std::vector<std::uint32_t> tally_stamp_;  ///< per cell: the report `tally_` belongs to
  std::vector<std::int32_t> tally_;         ///< per cell: points of the current report
  std::uint32_t report_ = 0;
  std::int32_t cells_visited_ = 0;
};

}  // namespace sf
