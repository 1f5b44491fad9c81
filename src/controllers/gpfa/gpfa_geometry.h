#pragma once
// GPFA's cell geometry and the spiral that searches a cell (docs/fidelity.md "GPFA").
//
// Cells: square, row-major from the arena's lower-left corner; gpfa.grid = arena-3x3 makes them
// a third of the arena side, fixed-size makes them gpfa.cell_size_m (a size that does not divide
// the arena gives a last row and column that extend past its edge).
//
// The spiral of a cell is motion/spiral.h's plain square spiral from the cell centre. Its rings
// lie one gap apart; the worst-placed point inside the rings is (2 - sqrt 2) gap from the path
// (beside the corner where each ring steps out to the next). Beyond the last ring (Chebyshev
// radius R), with s = half side - R: the cell's corners are sqrt 2 s from it, and the seam, where
// the last leg (cut at R) stops one gap short of the ring's first leg, hypot(gap / 2, s). With
// gpfa.fit_spiral_gap the gap is narrowed to R / ceil(R / gpfa.spiral_gap_m), so whole rings
// end exactly at R (the cell edge by default).
//
// A robot scanning every 0.5 s while driving at v detects everything within
// sqrt(r^2 - (v 0.5 s / 2)^2) of its track (r = cpfa.food_detection_radius_m): the scan reach.
// A cell is covered when its worst-placed point is within the scan reach.
#include <cstdint>
#include <optional>
#include <string>

#include "controllers/cpfa/cpfa_params.h"
#include "controllers/gpfa/gpfa_params.h"
#include "core/vec2.h"

namespace sf {

struct GridGeometry {
  int cols = 1;  ///< cells per side (the grid is square)
  double cell_m = 1.0;
  Vec2 origin;  ///< lower-left corner of cell 0

  std::int32_t cell_count() const { return cols * cols; }
  /// Cell containing p; points outside the grid go to the nearest cell. Row-major index.
  std::int32_t cell_of(Vec2 p) const;
  Vec2 centre_of(std::int32_t cell) const;
  /// p moved to the nearest point strictly inside `cell` (so that cell_of gives `cell`).
  Vec2 clamp_into(std::int32_t cell, Vec2 p) const;
};

/// ceil(arena / cell) cells per side over the square [-arena/2, arena/2]^2.
GridGeometry make_grid_geometry(double arena_size_m, double cell_size_m);
/// The cell side gpfa.grid asks for: arena.size_m / 3 or gpfa.cell_size_m.
double gpfa_cell_size_m(double arena_size_m, const GpfaParams& params);
GridGeometry gpfa_grid_geometry(double arena_size_m, const GpfaParams& params);

/// The spiral searching one cell.
struct CellSpiral {
  double gap_m = 0.0;
  std::int64_t rings = 0;  ///< whole rings around the centre
  double radius_m = 0.0;   ///< Chebyshev radius of the last ring (rings x gap)
};
CellSpiral fit_cell_spiral(double cell_m, const GpfaParams& params);
/// Distance from the spiral path (unclipped) to the farthest point of its cell.
double cell_spiral_worst_distance_m(double cell_m, const CellSpiral& spiral);
/// sqrt(r^2 - (v 0.5 s / 2)^2), or 0 when the scans are further apart than 2 r
/// (r = cpfa.food_detection_radius_m, v = the drive speed).
double gpfa_scan_reach_m(double forward_speed_mps, const CpfaParams& cpfa);

/// std::nullopt when a GPFA spiral covers its whole cell within the scan reach; otherwise a
/// one-line "key '...': reason".
std::optional<std::string> gpfa_spiral_problem(double arena_size_m, double forward_speed_mps,
                                               const CpfaParams& cpfa, const GpfaParams& gpfa);

}  // namespace sf
