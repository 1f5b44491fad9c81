#include "controllers/gpfa/gpfa_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {

namespace {

/// Keeps clamped points strictly inside a cell (in cell units).
constexpr double kInsideCell = 1e-9;
/// Rounding slack of the spiral radius: corners computed as sums of legs may exceed rings x gap
/// by a few ulps and must still count as inside.
constexpr double kRadiusSlackM = 1e-9;
constexpr double kSqrt2 = 1.41421356237309504880;
/// Worst distance from the square spiral to a point inside its rings, in gaps: beside the
/// corner where a ring steps out to the next, on the diagonal, sqrt2 t = 1 - t.
constexpr double kInnerWorstGaps = 2.0 - kSqrt2;

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

}  // namespace

std::int32_t GridGeometry::cell_of(Vec2 p) const {
  const double hi = static_cast<double>(cols) - kInsideCell;
  const double gx = std::clamp((p.x - origin.x) / cell_m, 0.0, hi);
  const double gy = std::clamp((p.y - origin.y) / cell_m, 0.0, hi);
  return static_cast<int>(gy) * cols + static_cast<int>(gx);
}

Vec2 GridGeometry::centre_of(std::int32_t cell) const {
  const int col = cell % cols;
  const int row = cell / cols;
  return origin + Vec2{(col + 0.5) * cell_m, (row + 0.5) * cell_m};
}

Vec2 GridGeometry::clamp_into(std::int32_t cell, Vec2 p) const {
  const int col = cell % cols;
  const int row = cell / cols;
  const double gx = std::clamp((p.x - origin.x) / cell_m, col + kInsideCell, col + 1 - kInsideCell);
  const double gy = std::clamp((p.y - origin.y) / cell_m, row + kInsideCell, row + 1 - kInsideCell);
  return origin + Vec2{gx * cell_m, gy * cell_m};
}

GridGeometry make_grid_geometry(double arena_size_m, double cell_size_m) {
  GridGeometry g;
  g.cols = std::max(1, static_cast<int>(std::ceil(arena_size_m / cell_size_m - 1e-9)));
  g.cell_m = cell_size_m;
  g.origin = {-0.5 * arena_size_m, -0.5 * arena_size_m};
  return g;
}

double gpfa_cell_size_m(double arena_size_m, const GpfaParams& params) {
  return params.grid == GpfaGrid::kArena3x3 ? arena_size_m / 3.0 : params.cell_size_m;
}

GridGeometry gpfa_grid_geometry(double arena_size_m, const GpfaParams& params) {
  if (params.grid == GpfaGrid::kArena3x3) {
    GridGeometry g = make_grid_geometry(arena_size_m, arena_size_m / 3.0);
    g.cols = 3;  // exactly, whatever the rounding of side / 3
    return g;
  }
  return make_grid_geometry(arena_size_m, params.cell_size_m);
}

CellSpiral fit_cell_spiral(double cell_m, const GpfaParams& p) {
  const double extent_m = p.spiral_radius_cells * cell_m;
  CellSpiral s;
  if (p.fit_spiral_gap) {
    s.rings = static_cast<std::int64_t>(std::ceil(extent_m / p.spiral_gap_m - 1e-9));
    s.gap_m = s.rings > 0 ? extent_m / static_cast<double>(s.rings) : p.spiral_gap_m;
  } else {
    s.rings = static_cast<std::int64_t>(std::floor(extent_m / p.spiral_gap_m + 1e-9));
    s.gap_m = p.spiral_gap_m;
  }
  s.radius_m = static_cast<double>(s.rings) * s.gap_m + kRadiusSlackM;
  return s;
}

double cell_spiral_worst_distance_m(double cell_m, const CellSpiral& s) {
  const double half = 0.5 * cell_m;
  const double strip = std::max(0.0, half - std::min(s.radius_m, half));
  if (s.rings == 0) return kSqrt2 * half;
  // Inside the rings; at the cell's corners beyond the last ring; and at the seam, where the
  // last leg (cut at the radius) ends one gap short of the first leg of that ring.
  const double seam = std::hypot(0.5 * s.gap_m, strip);
  return std::max({kInnerWorstGaps * s.gap_m, kSqrt2 * strip, seam});
}

double gpfa_scan_reach_m(double forward_speed_mps, const CpfaParams& cpfa) {
  constexpr double kScanPeriodS = 0.5;  // CPFA's decision period: scans run at 2 Hz
  const double r = cpfa.food_detection_radius_m;
  const double half_spacing = 0.5 * forward_speed_mps * kScanPeriodS;
  return half_spacing < r ? std::sqrt(r * r - half_spacing * half_spacing) : 0.0;
}

std::optional<std::string> gpfa_spiral_problem(double arena_size_m, double forward_speed_mps,
                                               const CpfaParams& cpfa, const GpfaParams& p) {
  const double cell_m = gpfa_cell_size_m(arena_size_m, p);
  const CellSpiral s = fit_cell_spiral(cell_m, p);
  const double reach = gpfa_scan_reach_m(forward_speed_mps, cpfa);
  const double worst = cell_spiral_worst_distance_m(cell_m, s);
  if (worst <= reach + 1e-12) return std::nullopt;
  const std::string reach_text = "the scan reach " + num(reach) + " m (detection radius " +
                                 num(cpfa.food_detection_radius_m) + " m, a scan every " +
                                 num(0.5 * forward_speed_mps) + " m of track)";
  const std::string cell_text = num(cell_m) + " m cell";
  if (s.rings > 0 && kInnerWorstGaps * s.gap_m > reach + 1e-12) {
    const std::string fitted = s.gap_m == p.spiral_gap_m ? ""
                                                         : " (" + num(p.spiral_gap_m) +
                                                               " fitted to the " + cell_text + ")";
    return "key 'gpfa.spiral_gap_m': a spiral gap of " + num(s.gap_m) + " m" + fitted +
           " leaves points " + num(kInnerWorstGaps * s.gap_m) + " m from the track, beyond " +
           reach_text + "; the widest gap that covers a cell is " + num(reach / kInnerWorstGaps) +
           " m";
  }
  const std::string cell_key = p.grid == GpfaGrid::kArena3x3 ? "arena.size_m" : "gpfa.cell_size_m";
  const std::string keys = p.fit_spiral_gap ? "key 'gpfa.spiral_radius_cells'"
                                            : "keys '" + cell_key + "' / 'gpfa.spiral_gap_m'";
  const double inside_m = 0.5 * cell_m - std::min(s.radius_m, 0.5 * cell_m);
  return keys + ": the spiral's last ring lies " + num(inside_m) + " m inside the edge of its " +
         cell_text + ", which leaves a strip along the cell edges unscanned: points " + num(worst) +
         " m from the track, beyond " + reach_text;
}

}  // namespace sf
