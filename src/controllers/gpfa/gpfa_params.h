#pragma once
// GPFA (grid-based CPFA) parameters. Owned by the GPFA controller; every choice the sources leave
// open is one of these, with its reason in docs/fidelity.md "GPFA".
#include <cstdint>

#include "core/fields.h"

namespace sf {

struct GpfaParams {
  double cell_size_m = 1.0;    ///< side of a visit-grid cell (14 x 14 cells on the paper arena)
  double spiral_gap_m = 0.16;  ///< spacing of spiral tracks: 3 whole rings fit a 1 m cell
  double spiral_radius_cells =
      0.49;                      ///< spiral extent (Chebyshev radius) in cells; inside the cell
  double report_period_s = 5.0;  ///< a trajectory point is recorded this often while searching
  std::int64_t visit_min_points = 3;  ///< reported points a cell needs for a visit; 0 = crossed
  std::int64_t max_reported_points = 100;  ///< points a robot keeps per trip (newest kept last)
  bool report_cpfa_search = false;    ///< CPFA-style searches (site fidelity, pheromone) count too
  bool scan_while_travelling = true;  ///< look for resources on the way to the target cell
  bool random_walk_after_spiral = false;  ///< after an empty spiral: CPFA random walk, not home
  bool resume_interrupted_spiral = true;  ///< a spiral cut short by a pickup is finished later

  void visit_fields(FieldVisitor& v) {
    v.real("cell_size_m", cell_size_m, {0.05, 1000.0, true}, "m", "side of a visit-grid cell");
    v.real("spiral_gap_m", spiral_gap_m, {0.01, 100.0, true}, "m",
           "spacing between adjacent tracks of the search spiral");
    v.real("spiral_radius_cells", spiral_radius_cells, {0.0, 100.0, true}, "cells",
           "Chebyshev radius of the search spiral around the cell centre (0.5 = the cell edge)");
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
