// GPFA's cells and the spiral that searches one: the cell geometry of both grids, the fitted
// spiral covering every point of its cell within the scan reach (on the ideal path, and on the
// path a simulated robot actually drives), the configuration check refusing cell / gap pairs that
// leave strips unscanned, and the grids of the paper's arenas covering every resource position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/config_limits.h"
#include "controllers/gpfa/gpfa_controller.h"
#include "controllers/gpfa/gpfa_geometry.h"
#include "motion/spiral.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"
#include "spatial/uniform_grid.h"
#include "world/world_params.h"

namespace sf {
namespace {

using Path = std::vector<Vec2>;

Path follow(SquareSpiral s, Vec2 start) {
  Path path{start};
  for (int n = 0; n < 1'000'000 && !s.finished(); ++n) {
    path.push_back(s.waypoint());
    s.advance();
  }
  return path;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len_sq = ab.norm_sq();
  const double t = len_sq > 0.0 ? std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

/// Segments of a polyline (or all pairs of consecutive points) in a grid, for fast nearest
/// queries over dense samples.
class PathIndex {
 public:
  PathIndex(const Path& path, double cell_m) : path_(path), cell_m_(cell_m) {
    std::vector<Vec2> mids;
    for (size_t k = 1; k < path.size(); ++k) {
      // Long segments are indexed at points every cell_m so a query finds them.
      const double len = distance(path[k - 1], path[k]);
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / cell_m)));
      for (int j = 0; j <= pieces; ++j) {
        mids.push_back(path[k - 1] + (path[k] - path[k - 1]) * (double(j) / pieces));
        owner_.push_back(static_cast<std::uint32_t>(k));
      }
    }
    Vec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
    for (const Vec2& m : mids) {
      lo = {std::min(lo.x, m.x), std::min(lo.y, m.y)};
      hi = {std::max(hi.x, m.x), std::max(hi.y, m.y)};
    }
    grid_.rebuild(mids, cell_m, {lo - Vec2{1, 1}, hi + Vec2{1, 1}});
  }
  /// Distance to the path, exact when it is below `cell_m` (else at least cell_m).
  double distance_to(Vec2 p) const {
    double best = 2.0 * cell_m_;
    grid_.for_each_within(p, 2.0 * cell_m_, [&](std::uint32_t i) {
      const std::uint32_t k = owner_[i];
      best = std::min(best, segment_distance(p, path_[k - 1], path_[k]));
    });
    return best;
  }

 private:
  Path path_;
  double cell_m_;
  std::vector<std::uint32_t> owner_;
  UniformGrid grid_;
};

/// Largest distance from a point of the rectangle [lo, hi] to the path, on a grid of `step`.
double worst_distance(const PathIndex& index, Vec2 lo, Vec2 hi, double step) {
  double worst = 0.0;
  const int nx = static_cast<int>(std::ceil((hi.x - lo.x) / step));
  const int ny = static_cast<int>(std::ceil((hi.y - lo.y) / step));
  for (int ix = 0; ix <= nx; ++ix)
    for (int iy = 0; iy <= ny; ++iy) {
      const Vec2 p{std::min(hi.x, lo.x + ix * step), std::min(hi.y, lo.y + iy * step)};
      worst = std::max(worst, index.distance_to(p));
    }
  return worst;
}

SimConfig gpfa_config(double arena_m) {
  SimConfig c;
  c.swarm.algorithm = algorithm_index("gpfa");
  c.arena.size_m = arena_m;
  return c;
}

// ---- Cell geometry ---------------------------------------------------------------------

TEST(GpfaCells, Arena3x3SplitsEveryArenaIntoThirds) {
  for (double arena : {8.0, 10.0, 12.0, 14.0, 16.0, 7.3}) {
    const GridGeometry g = gpfa_grid_geometry(arena, gpfa_config(arena).params<GpfaParams>());
    EXPECT_EQ(g.cols, 3) << arena;
    EXPECT_DOUBLE_EQ(g.cell_m, arena / 3.0);
    EXPECT_EQ(g.cell_of({-0.5 * arena + 1e-6, -0.5 * arena + 1e-6}), 0);
    EXPECT_EQ(g.cell_of({0.5 * arena - 1e-6, 0.5 * arena - 1e-6}), 8);
    EXPECT_EQ(g.cell_of({0.0, 0.0}), 4);  // the nest is in the centre cell
    EXPECT_NEAR(g.centre_of(4).x, 0.0, 1e-12);
    EXPECT_NEAR(g.centre_of(4).y, 0.0, 1e-12);
    EXPECT_NEAR(g.centre_of(2).x, arena / 3.0, 1e-12);
    EXPECT_NEAR(g.centre_of(2).y, -arena / 3.0, 1e-12);
  }
}

TEST(GpfaCells, FixedSizeKeepsTheOldOneMetreGrid) {
  SimConfig c = gpfa_config(14.0);
  c.params<GpfaParams>().grid = GpfaGrid::kFixedSize;
  const GridGeometry g = gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>());
  EXPECT_EQ(g.cols, 14);
  EXPECT_DOUBLE_EQ(g.cell_m, 1.0);
  EXPECT_EQ(g.cell_of({0.5, 0.5}), 7 * 14 + 7);
  c.params<GpfaParams>().cell_size_m = 14.0 / 3.0;  // fixed cells of a third of the paper arena
  c.arena.size_m = 16.0;
  EXPECT_EQ(gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>()).cols,
            4);  // the last column extends past the edge
  c.arena.size_m = 14.0;
  EXPECT_EQ(gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>()).cols, 3);
}

TEST(GpfaCells, ClampIntoKeepsAPointInItsCell) {
  const GridGeometry g = make_grid_geometry(14.0, 14.0 / 3.0);
  for (std::int32_t cell = 0; cell < g.cell_count(); ++cell)
    for (Vec2 p : {Vec2{-9, -9}, Vec2{9, 9}, Vec2{0, 0}, Vec2{2.3333333333333335, -2.3333}}) {
      const Vec2 q = g.clamp_into(cell, p);
      EXPECT_EQ(g.cell_of(q), cell);
      const bool inside = std::abs(p.x) < 7.0 && std::abs(p.y) < 7.0 && g.cell_of(p) == cell;
      if (inside) {
        EXPECT_NEAR(distance(p, q), 0.0, 1e-8);
      }
    }
}

// ---- The fitted spiral -------------------------------------------------------------------

TEST(GpfaSpiral, FittedGapEndsWholeRingsAtTheCellEdge) {
  GpfaParams p;
  for (double cell : {1.0, 8.0 / 3.0, 10.0 / 3.0, 4.0, 14.0 / 3.0, 16.0 / 3.0, 0.3}) {
    const CellSpiral s = fit_cell_spiral(cell, p);
    EXPECT_LE(s.gap_m, p.spiral_gap_m + 1e-12) << cell;
    if (s.rings > 1) {  // fewest rings: one ring fewer would need a gap wider than allowed
      EXPECT_GT(s.gap_m * s.rings / (s.rings - 1.0), p.spiral_gap_m) << cell;
    }
    EXPECT_NEAR(s.rings * s.gap_m, 0.5 * cell, 1e-12) << cell;
    EXPECT_NEAR(s.radius_m, 0.5 * cell, 1e-8) << cell;
  }
  const CellSpiral paper = fit_cell_spiral(14.0 / 3.0, p);  // 0.16 m at most: 15 rings
  EXPECT_EQ(paper.rings, 15);
  EXPECT_NEAR(paper.gap_m, 7.0 / 3.0 / 15.0, 1e-12);
  p.spiral_gap_m = 0.18;  // the N-region DDSA's gap: 13 rings
  EXPECT_EQ(fit_cell_spiral(14.0 / 3.0, p).rings, 13);
  p.fit_spiral_gap = false;  // the gap as given: whole rings inside the radius
  const CellSpiral raw = fit_cell_spiral(1.0, p);
  EXPECT_EQ(raw.rings, 2);
  EXPECT_DOUBLE_EQ(raw.gap_m, 0.18);
}

/// The ideal path of a cell's spiral covers the cell: the largest distance from a point of the
/// cell to the path is the predicted worst distance, and within the scan reach.
TEST(GpfaSpiral, EveryPointOfTheCellIsWithinTheScanReachOfThePath) {
  const SimConfig config = gpfa_config(14.0);
  const double reach =
      gpfa_scan_reach_m(config.motion.forward_speed_mps, config.params<CpfaParams>());
  EXPECT_NEAR(reach, std::sqrt(0.13 * 0.13 - 0.04 * 0.04), 1e-12);
  for (double cell : {1.0, 8.0 / 3.0, 14.0 / 3.0, 16.0 / 3.0}) {
    for (double step : {0.0, 0.5}) {
      GpfaParams p;
      const CellSpiral s = fit_cell_spiral(cell, p);
      const Vec2 centre{0.3, -0.2};
      SquareSpiral spiral = make_square_spiral(centre, s.gap_m, s.radius_m);
      if (step > 0.0) spiral.max_step_m = step;
      const Path path = follow(spiral, centre);
      const PathIndex index(path, 0.25);
      const Vec2 half{0.5 * cell, 0.5 * cell};
      const double worst = worst_distance(index, centre - half, centre + half, 0.01);
      EXPECT_LE(worst, cell_spiral_worst_distance_m(cell, s) + 1e-8) << cell;
      EXPECT_GE(worst, cell_spiral_worst_distance_m(cell, s) - 0.01) << cell;
      EXPECT_LE(worst, reach) << cell;
      // Every waypoint stays in the cell: the outer ring runs along its edge, not beyond.
      for (const Vec2& w : path) {
        EXPECT_LE(std::abs(w.x - centre.x), 0.5 * cell + 1e-8);
        EXPECT_LE(std::abs(w.y - centre.y), 0.5 * cell + 1e-8);
      }
    }
  }
}

// ---- Configuration check -----------------------------------------------------------------

/// config_problem refuses exactly the cell / gap pairs whose spiral leaves points of its cell
/// beyond the scan reach (measured on the ideal path, sampled every 1 cm: the sampled worst is
/// at most 0.71 cm below the true one).
TEST(GpfaSpiral, ConfigCheckRefusesExactlyTheSpiralsThatLeaveStrips) {
  constexpr double kSample = 0.01;
  int refused = 0, accepted = 0;
  for (bool fit : {true, false})
    for (double gap : {0.12, 0.16, 0.18, 0.2, 0.21, 0.22, 0.25})
      for (double radius : {0.5, 0.47, 0.45, 0.4})
        for (double cell : {1.0, 1.7, 2.9}) {
          SimConfig c = gpfa_config(14.0);
          c.params<GpfaParams>().grid = GpfaGrid::kFixedSize;
          c.params<GpfaParams>().cell_size_m = cell;
          c.params<GpfaParams>().spiral_gap_m = gap;
          c.params<GpfaParams>().spiral_radius_cells = radius;
          c.params<GpfaParams>().fit_spiral_gap = fit;
          const CellSpiral s = fit_cell_spiral(cell, c.params<GpfaParams>());
          const Path path = follow(make_square_spiral({0, 0}, s.gap_m, s.radius_m), {0, 0});
          const PathIndex index(path, 0.5);  // exact up to 1 m
          const Vec2 half{0.5 * cell, 0.5 * cell};
          const double worst = worst_distance(index, half * -1.0, half, kSample);
          const double predicted = cell_spiral_worst_distance_m(cell, s);
          EXPECT_LE(worst, predicted + 1e-8) << fit << " " << gap << " " << radius << " " << cell;
          EXPECT_GE(worst, predicted - 0.71 * kSample) << fit << " " << gap << " " << radius;
          const auto problem = config_problem(c);
          if (problem) {
            ++refused;
            EXPECT_GT(predicted,
                      gpfa_scan_reach_m(c.motion.forward_speed_mps, c.params<CpfaParams>()))
                << *problem;
            EXPECT_EQ(problem->rfind("key", 0), 0u) << *problem;
            EXPECT_EQ(problem->find('\n'), std::string::npos);
          } else {
            ++accepted;
            EXPECT_LE(worst, gpfa_scan_reach_m(c.motion.forward_speed_mps, c.params<CpfaParams>()))
                << fit << " " << gap << " " << radius;
          }
        }
  EXPECT_GT(refused, 20);
  EXPECT_GT(accepted, 20);
}

TEST(GpfaSpiral, ConfigCheckNamesTheKeyAtFault) {
  SimConfig c = gpfa_config(14.0);
  EXPECT_FALSE(config_problem(c));
  c.params<GpfaParams>().spiral_gap_m = 0.25;
  auto problem = config_problem(c);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind("key 'gpfa.spiral_gap_m': a spiral gap of", 0), 0u) << *problem;
  c = gpfa_config(14.0);
  c.params<GpfaParams>().spiral_radius_cells = 0.4;
  problem = config_problem(c);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind("key 'gpfa.spiral_radius_cells'", 0), 0u) << *problem;
  c = gpfa_config(14.0);
  c.params<GpfaParams>().grid = GpfaGrid::kFixedSize;
  c.params<GpfaParams>().fit_spiral_gap =
      false;  // 1 m cells, 0.18 m as given: rings at 0.18 and 0.36 m only
  c.params<GpfaParams>().spiral_gap_m = 0.18;
  problem = config_problem(c);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind("keys 'gpfa.cell_size_m' / 'gpfa.spiral_gap_m'", 0), 0u) << *problem;
  c.params<GpfaParams>().spiral_gap_m =
      0.16;  // the former 1 m grid's 0.16 m gap: rings up to 0.48 m
  c.params<GpfaParams>().spiral_radius_cells = 0.49;
  EXPECT_FALSE(config_problem(c));
  c.swarm.algorithm = algorithm_index("cpfa");  // only GPFA runs are checked
  c.params<GpfaParams>().spiral_gap_m = 0.5;
  EXPECT_FALSE(config_problem(c));
}

// ---- The paper's arenas: the nine clipped spirals cover every resource position ----------

TEST(GpfaSpiral, TheNineSpiralsOfEachPaperArenaCoverEveryResourcePosition) {
  for (double arena : {8.0, 10.0, 12.0, 14.0, 16.0}) {
    SimConfig c = gpfa_config(arena);
    const GridGeometry g = gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>());
    const CellSpiral s = fit_cell_spiral(g.cell_m, c.params<GpfaParams>());
    const double forage = c.arena.forage_half_m();
    Path all;
    std::vector<Path> paths;
    for (std::int32_t cell = 0; cell < g.cell_count(); ++cell) {
      const Vec2 centre = g.centre_of(cell);
      paths.push_back(follow(make_square_spiral(centre, s.gap_m, s.radius_m, forage), centre));
    }
    // Resources lie within the forage square less their radius.
    const double edge = forage - c.resources.item_radius_m;
    double worst = 0.0;
    for (const Path& path : paths) {
      const PathIndex index(path, 0.25);
      for (std::int32_t cell = 0; cell < g.cell_count(); ++cell) {
        const Vec2 centre = g.centre_of(cell);
        if (distance(centre, path.front()) > 1e-9) continue;
        const Vec2 lo{std::max(-edge, centre.x - 0.5 * g.cell_m),
                      std::max(-edge, centre.y - 0.5 * g.cell_m)};
        const Vec2 hi{std::min(edge, centre.x + 0.5 * g.cell_m),
                      std::min(edge, centre.y + 0.5 * g.cell_m)};
        worst = std::max(worst, worst_distance(index, lo, hi, 0.02));
      }
    }
    EXPECT_LE(worst, gpfa_scan_reach_m(c.motion.forward_speed_mps, c.params<CpfaParams>()))
        << arena;
  }
}

// ---- The path a simulated robot drives ---------------------------------------------------

/// Scan positions (half-second ticks) of robot 0 during its first spiral, in a run where it
/// finds nothing (a detection radius too small to pick the one resource up), and for 2 s after:
/// the drive to the last waypoint goes on after the spiral counts as finished (within the
/// target tolerance), and the random walk that follows scans too.
struct DrivenSpiral {
  std::vector<Vec2> scans;
  std::int32_t cell = -1;
};

DrivenSpiral drive_one_spiral(SimConfig c) {
  c.swarm.robots = 1;
  c.resources.count = 1;
  c.params<CpfaParams>().food_detection_radius_m = 1e-3;
  c.run.max_time_s = 3000.0;
  DrivenSpiral out;
  int after = 0;
  RunHooks hooks;
  hooks.sample_every_ticks = c.run.ticks_per_second / 2;
  hooks.on_sample = [&](const Snapshot& s) {
    const RobotSnapshot& r = s.robots[0];
    const bool spiralling = r.state == 5;
    if ((spiralling && after == 0) || (!spiralling && !out.scans.empty() && after++ < 4))
      out.scans.push_back(r.position);
  };
  simulate(c, &hooks);
  const GridGeometry g = gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>());
  if (!out.scans.empty()) out.cell = g.cell_of(out.scans[out.scans.size() / 2]);
  return out;
}

/// Largest distance from a point of the cell (clipped to where resources can lie) to the nearest
/// scan position (capped at 1 m).
double worst_scan_distance(const DrivenSpiral& d, const SimConfig& c) {
  const GridGeometry g = gpfa_grid_geometry(c.arena.size_m, c.params<GpfaParams>());
  const Vec2 centre = g.centre_of(d.cell);
  const double edge = c.arena.forage_half_m() - c.resources.item_radius_m;
  const Vec2 lo{std::max(-edge, centre.x - 0.5 * g.cell_m),
                std::max(-edge, centre.y - 0.5 * g.cell_m)};
  const Vec2 hi{std::min(edge, centre.x + 0.5 * g.cell_m),
                std::min(edge, centre.y + 0.5 * g.cell_m)};
  UniformGrid scans;
  scans.rebuild(d.scans, 0.5, {lo - Vec2{1, 1}, hi + Vec2{1, 1}});
  double worst = 0.0;
  constexpr double kStep = 0.01;
  for (double x = lo.x; x <= hi.x + 1e-12; x += kStep)
    for (double y = lo.y; y <= hi.y + 1e-12; y += kStep) {
      double best = 1.0;
      scans.for_each_within({x, y}, 1.0, [&](std::uint32_t i) {
        best = std::min(best, distance(d.scans[i], Vec2{x, y}));
      });
      worst = std::max(worst, best);
    }
  return worst;
}

/// The same on the path a simulated robot drives (open-loop drives, under-rotating turns, the
/// target tolerance): every point of the cell lies within the detection radius of a scan.
TEST(GpfaSpiral, ADrivenSpiralScansItsWholeCell) {
  for (GpfaGrid grid : {GpfaGrid::kArena3x3, GpfaGrid::kFixedSize}) {
    for (std::int64_t seed : {1, 2, 3}) {
      SimConfig c = gpfa_config(14.0);
      c.run.seed = seed;
      c.params<GpfaParams>().grid = grid;
      const DrivenSpiral d = drive_one_spiral(c);
      ASSERT_GE(d.cell, 0);
      EXPECT_GT(d.scans.size(), grid == GpfaGrid::kArena3x3 ? 1500u : 120u);
      const double worst = worst_scan_distance(d, c);
      EXPECT_LE(worst, c.params<CpfaParams>().food_detection_radius_m)
          << static_cast<int>(grid) << " seed " << seed << " cell " << d.cell;
    }
  }
}

}  // namespace
}  // namespace sf
