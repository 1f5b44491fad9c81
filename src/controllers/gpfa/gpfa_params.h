#pragma once
// GPFA (grid-based CPFA) parameters. Owned by the GPFA controller; every choice the sources leave
// open is one of these, with its reason in docs/fidelity.md "GPFA".
#include <array>
#include <cstdint>
#include <string_view>

#include "core/fields.h"

namespace sf {

/// How the arena is divided into visit cells, and which cells a grid trip may choose from.
enum class GpfaGrid : std::uint8_t {
  kArena3x3,   ///< 3 x 3 cells over the arena (side / 3); the least visited of all nine
  kFixedSize,  ///< cells of gpfa.cell_size_m; the least visited of the 3 x 3 block around the last
};
inline constexpr std::array<std::string_view, 2> kGpfaGridNames = {"arena-3x3", "fixed-size"};

struct GpfaParams {
  GpfaGrid grid = GpfaGrid::kArena3x3;
  double cell_size_m = 1.0;           ///< fixed-size grid: side of a cell (the former 1 m grid)
  double spiral_gap_m = 0.16;         ///< widest spacing of spiral tracks (the N-region DDSA's gap)
  double spiral_radius_cells = 0.5;   ///< spiral extent (Chebyshev radius) in cells: to the edge
  bool fit_spiral_gap = true;         ///< narrow the gap so whole rings end at the extent
  double spiral_step_m = 0.5;         ///< longest single drive along a spiral leg (0 = whole leg)
  double report_period_s = 5.0;       ///< a trajectory point is recorded this often while searching
  std::int64_t visit_min_points = 3;  ///< reported points a cell needs for a visit; 0 = crossed
  std::int64_t max_reported_points = 100;  ///< points a robot keeps per trip (newest kept last)
  bool report_cpfa_search = false;    ///< CPFA-style searches (site fidelity, pheromone) count too
  bool report_travel = false;         ///< the drive to the cell is recorded and reported too
  bool scan_while_travelling = true;  ///< look for resources on the way to the target cell
  bool random_walk_after_spiral = true;   ///< after an empty spiral: CPFA random walk, not home
  bool resume_interrupted_spiral = true;  ///< a spiral cut short by a pickup is finished later

  void visit_fields(FieldVisitor& v) {
    visit_enum(v, "grid", grid, kGpfaGridNames,
               "visit cells: arena-3x3 (3 x 3 cells over the arena, the next cell the least "
               "visited of all nine) or fixed-size (cells of gpfa.cell_size_m, the next cell the "
               "least visited of the 3 x 3 block around the robot's last spiral)");
    v.real("cell_size_m", cell_size_m, {0.05, 1000.0, true}, "m",
           "side of a visit-grid cell (gpfa.grid = fixed-size only)");
    v.real("spiral_gap_m", spiral_gap_m, {0.01, 100.0, true}, "m",
           "widest spacing between adjacent tracks of the search spiral (narrowed to fit the "
           "cell when gpfa.fit_spiral_gap)");
    v.real("spiral_radius_cells", spiral_radius_cells, {0.0, 100.0, true}, "cells",
           "Chebyshev radius of the search spiral around the cell centre (0.5 = the cell edge)");
    v.boolean("fit_spiral_gap", fit_spiral_gap,
              "narrow the spiral gap so that a whole number of rings ends exactly at the spiral "
              "radius (else the gap is used as given and the spiral stops at its last whole "
              "ring inside the radius)");
    v.real("spiral_step_m", spiral_step_m, {0.0, 1000.0}, "m",
           "longest drive along a spiral leg: longer legs are driven in equal steps, each "
           "re-aimed at the leg (0 = a leg in one drive)");
    v.real("report_period_s", report_period_s, {0.0625, 3600.0}, "s",
           "period of the trajectory points recorded while searching and reported at the nest");
    v.integer("visit_min_points", visit_min_points, {0, 1'000'000},
              "reported points of one trip a cell must hold to gain a visit; 0 = every cell the "
              "polyline through the points crosses");
    v.integer("max_reported_points", max_reported_points, {2, 1'000'000},
              "trajectory points kept per trip (when full, the last one is overwritten)");
    v.boolean("report_cpfa_search", report_cpfa_search,
              "also record and report the trajectory of CPFA searches (site fidelity, pheromone, "
              "random walk); else only spiral searches count as visits");
    v.boolean("report_travel", report_travel,
              "also record and report the drive to the target cell (else only spiral points, "
              "each credited to the cell being spiralled)");
    v.boolean("scan_while_travelling", scan_while_travelling,
              "pick up resources on the way to the target cell (else only while searching)");
    v.boolean("random_walk_after_spiral", random_walk_after_spiral,
              "after a spiral without a find, search by CPFA random walk instead of returning");
    v.boolean(
        "resume_interrupted_spiral", resume_interrupted_spiral,
        "the next uninformed trip after a pickup mid-spiral resumes that spiral at the pickup "
        "point (else the nest assigns a new cell)");
  }
};

}  // namespace sf
