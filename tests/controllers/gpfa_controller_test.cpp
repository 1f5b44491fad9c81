// GPFA's robot and nest on hand-built perceptions: the grid trip (arena-3x3 and the fixed-size
// 1 m grid), the spiral, reporting the trajectory at the nest and the cell it credits, resuming a
// spiral cut short by a pickup, the random-walk fallback after an empty spiral; and whole small
// runs with their telemetry.
#include "controllers/gpfa/gpfa_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config/result_json.h"
#include "controller_harness.h"
#include "from_config.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"

namespace sf {
namespace {

struct GpfaFixture : ControllerHarness<GpfaController> {
  void SetUp() override {
    config.swarm.algorithm = algorithm_index("gpfa");
    config.params<CpfaParams>().rate_site_fidelity = 100.0;  // P(k; 100) ~ 0: never site fidelity
    config.params<CpfaParams>().rate_laying_pheromone = 100.0;  // never a pheromone
    set_food({});
    advance(0);
  }
};

/// The former 1 m grid: cells of gpfa.cell_size_m, the next cell from the 3x3 block.
struct GpfaFixedGridFixture : GpfaFixture {
  void SetUp() override {
    GpfaFixture::SetUp();
    config.params<GpfaParams>().grid = GpfaGrid::kFixedSize;
    config.params<GpfaParams>().random_walk_after_spiral = false;
  }
};

TEST_F(GpfaFixedGridFixture, FirstTripGoesToACellOfTheNestBlockAndSpiralsThere) {
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  EXPECT_EQ(state(c), "returning");
  in.position = {0.0, 0.0};
  const Command out = step(c, nest);
  EXPECT_EQ(state(c), "to_cell");
  ASSERT_TRUE(out.set_target);
  EXPECT_FALSE(out.heading_to_nest);
  // The nest centre lies in the cell [0,1]^2; the target is the centre of a cell of its block.
  const VisitGrid& g = nest.grid();
  const std::int32_t cell = g.cell_of(out.target);
  EXPECT_EQ(g.centre_of(cell), out.target);
  EXPECT_LE(std::abs(cell % 14 - 7), 1);
  EXPECT_LE(std::abs(cell / 14 - 7), 1);
  in.position = out.target;
  advance(1);
  const Command spiral = step(c, nest);
  EXPECT_EQ(state(c), "spiralling");
  ASSERT_TRUE(spiral.set_target);
  // The gap (0.16 m at most) fitted to a 1 m cell: four rings of 1/8 m, the last along the
  // cell edge.
  EXPECT_EQ(c.cell_spiral().rings, 4);
  EXPECT_NEAR(c.cell_spiral().gap_m, 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(spiral.target.x, out.target.x, 1e-12);
  EXPECT_NEAR(spiral.target.y, out.target.y + 1.0 / 8.0, 1e-12);
}

TEST_F(GpfaFixedGridFixture, AnEmptySpiralIsReportedAndCountsItsCellOnly) {
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  in.position = {0.0, 0.0};
  const Vec2 cell_centre = step(c, nest).target;
  follow(c, nest, [&] { return state(c) == "returning"; });
  ASSERT_EQ(state(c), "returning");  // the spiral ended without a find: home to report
  const std::int32_t points = static_cast<std::int32_t>(c.trajectory(0).size());
  EXPECT_GE(points, 8);  // a ~60 s spiral sampled every 5 s
  // The outer ring runs along the cell's edge; every point is credited to the cell itself.
  for (const Vec2& p : c.trajectory(0))
    EXPECT_EQ(nest.grid().cell_of(p), nest.grid().cell_of(cell_centre));
  EXPECT_EQ(nest.grid().cells_visited(), 0);  // nothing reported before the nest
  in.position = {0.0, 0.0};
  advance(1);
  step(c, nest);
  EXPECT_EQ(nest.grid().visits(nest.grid().cell_of(cell_centre)), 1);
  EXPECT_EQ(nest.grid().cells_visited(), 1);
  EXPECT_TRUE(c.trajectory(0).empty());
  // The next cell is chosen around the spiralled cell, and avoids it (count 1 vs 0).
  EXPECT_EQ(state(c), "to_cell");
  const std::int32_t next = nest.grid().cell_of(in.target);
  const std::int32_t last = nest.grid().cell_of(cell_centre);
  EXPECT_NE(next, last);
  EXPECT_LE(std::abs(next % 14 - last % 14), 1);
  EXPECT_LE(std::abs(next / 14 - last / 14), 1);
}

TEST_F(GpfaFixture, Arena3x3TripsGoToTheLeastVisitedOfTheNineCells) {
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  ASSERT_EQ(nest.grid().cell_count(), 9);
  // Every cell but one visited once: every choice is that one, wherever the robot last was.
  const GridGeometry& g = nest.grid().geometry();
  std::vector<Vec2> visited;  // three points per cell: config.params<GpfaParams>().visit_min_points
  for (std::int32_t cell = 0; cell < 9; ++cell)
    for (int k = 0; k < 3 && cell != 2; ++k) visited.push_back(g.centre_of(cell));
  nest.report(visited, 10.0);
  ASSERT_EQ(nest.grid().cells_visited(), 8);
  for (Vec2 reference : {Vec2{-6, -6}, Vec2{6, 6}, Vec2{0, 0}})
    EXPECT_EQ(nest.choose_cell(reference), 2);
  // The trip drives to that cell's centre.
  in.position = {0.0, 0.0};
  const Command out = step(c, nest);
  EXPECT_EQ(state(c), "to_cell");
  EXPECT_NEAR(out.target.x, 14.0 / 3.0, 1e-12);
  EXPECT_NEAR(out.target.y, -14.0 / 3.0, 1e-12);
}

/// A robot pushed out of its cell while spiralling (traffic at a ring along the edge) reports
/// points of its own cell only: the neighbour, not searched, gains no visit.
TEST_F(GpfaFixture, ASpiralPushedIntoTheNeighbourCreditsItsOwnCellOnly) {
  config.params<GpfaParams>().random_walk_after_spiral = false;
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  in.position = {0.0, 0.0};
  const Vec2 centre = step(c, nest).target;
  const GridGeometry& g = nest.grid().geometry();
  const std::int32_t own = g.cell_of(centre);
  in.position = centre;
  advance(1);
  step(c, nest);
  ASSERT_EQ(state(c), "spiralling");
  // 60 s beyond the cell's edge that faces the arena centre, well inside the neighbour.
  const double towards_centre = centre.x > 0.0 ? -1.0 : 1.0;
  const Vec2 across = centre + Vec2{towards_centre * (0.5 * g.cell_m + 0.4), 0.0};
  ASSERT_NE(g.cell_of(across), own);
  in.position = across;
  for (int k = 0; k < 60 * 16; ++k) {
    advance(1);
    step(c, nest);
  }
  ASSERT_EQ(state(c), "spiralling");
  EXPECT_GE(c.trajectory(0).size(), 12u);
  for (const Vec2& p : c.trajectory(0)) EXPECT_EQ(g.cell_of(p), own);
  // Home with it: one visit, to the cell spiralled.
  in.position = centre;
  follow(c, nest, [&] { return state(c) == "returning"; });
  in.position = {0.0, 0.0};
  advance(1);
  step(c, nest);
  EXPECT_EQ(nest.grid().cells_visited(), 1);
  EXPECT_EQ(nest.grid().visits(own), 1);
}

/// After a spiral without a find the robot goes on searching by CPFA's random walk (the
/// fallback), which can find what the spiral missed; with the option off it returns home.
TEST_F(GpfaFixture, AnEmptySpiralFallsBackToARandomWalk) {
  config.arena.size_m = 3.0;  // 1 m cells: a short spiral
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  in.position = {0.0, 0.0};
  step(c, nest);
  follow(c, nest, [&] { return state(c) == "random_walk"; });
  ASSERT_EQ(state(c), "random_walk");
  EXPECT_EQ(c.robot(0).cpfa.state, CpfaState::kSearching);
  EXPECT_FALSE(c.robot(0).cpfa.informed);
  EXPECT_EQ(c.robot(0).counters.spirals_finished, 1);
  EXPECT_EQ(c.robot(0).counters.random_walks, 1);
  // A resource where the walker's next step ends.
  set_food({in.target});
  follow(c, nest, [&] { return c.robot(0).cpfa.holding_food || state(c) == "returning"; });
  ASSERT_TRUE(c.robot(0).cpfa.holding_food);
  EXPECT_EQ(c.robot(0).counters.random_walk_pickups, 1);
  EXPECT_EQ(state(c), "surveying");
}

TEST_F(GpfaFixture, WithoutTheFallbackAnEmptySpiralGoesHome) {
  config.arena.size_m = 3.0;
  config.params<GpfaParams>().random_walk_after_spiral = false;
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  in.position = {0.0, 0.0};
  step(c, nest);
  follow(c, nest, [&] { return state(c) != "to_cell" && state(c) != "spiralling"; });
  EXPECT_EQ(state(c), "returning");
  EXPECT_EQ(c.robot(0).counters.random_walks, 0);
  EXPECT_EQ(c.robot(0).counters.spirals_finished, 1);
}

TEST_F(GpfaFixture, APickupCutsTheSpiralWhichTheNextTripResumes) {
  const ControllerContext ctx = test::context_for(config, 1);
  GpfaController c = make_controller<GpfaController>(ctx, config);
  GpfaNest nest = c.make_nest(ctx);
  in.position = {0.0, 0.0};
  const Vec2 cell_centre = step(c, nest).target;
  // A resource on the second ring of the spiral.
  const Vec2 item = cell_centre + Vec2{0.32, 0.1};
  set_food({item});
  follow(c, nest, [&] { return c.robot(0).cpfa.holding_food; });
  ASSERT_TRUE(c.robot(0).cpfa.holding_food);
  const Vec2 pickup_at = in.position;
  const Vec2 next_waypoint = c.robot(0).spiral.waypoint();
  EXPECT_TRUE(c.robot(0).spiral_pending);
  set_food({});
  follow(c, nest, [&] { return state(c) == "returning"; });  // survey, then home
  in.position = {0.0, 0.0};
  advance(1);
  const Command out = step(c, nest);
  EXPECT_TRUE(out.deliver);
  EXPECT_EQ(state(c), "to_cell");
  EXPECT_EQ(in.target, pickup_at);  // back to where the spiral was left
  in.position = in.target;
  advance(1);
  step(c, nest);
  EXPECT_EQ(state(c), "spiralling");
  EXPECT_EQ(in.target, next_waypoint);  // and on along it
}

TEST_F(GpfaFixture, NestTargetsStayInsideTheForageSquare) {
  config.params<GpfaParams>().cell_size_m =
      3.0;  // 5 columns: the last ones extend past the arena edge
  GpfaNest nest = test::nest_for<GpfaController>(config);
  const double h = config.arena.forage_half_m();
  for (Vec2 ref : {Vec2{6.9, 6.9}, Vec2{-6.9, 6.9}, Vec2{6.9, -6.9}, Vec2{0, 0}}) {
    for (int k = 0; k < 20; ++k) {
      const Vec2 t = nest.target_of(nest.choose_cell(ref));
      EXPECT_LE(std::abs(t.x), h);
      EXPECT_LE(std::abs(t.y), h);
    }
  }
}

SimConfig small_arena(int algorithm) {
  SimConfig c;
  c.swarm.algorithm = algorithm;
  c.swarm.robots = 6;
  c.swarm.placement = Placement::kNest;
  c.arena.size_m = 4.0;
  c.resources.count = 12;
  c.run.max_time_s = 4000.0;
  return c;
}

TEST(GpfaScenario, CollectsEveryResourceOfASmallArena) {
  for (std::int64_t seed : {1, 2, 3}) {
    SimConfig c = small_arena(algorithm_index("gpfa"));
    c.run.seed = seed;
    const RunResult r = simulate(c);
    EXPECT_EQ(r.collected, 12) << seed;
    ASSERT_TRUE(r.completion_s.has_value()) << seed;
  }
}

TEST(GpfaScenario, SameSeedSameRunDifferentSeedDifferentRun) {
  SimConfig c = small_arena(algorithm_index("gpfa"));
  const std::string a = run_result_json(c, simulate(c));
  EXPECT_EQ(run_result_json(c, simulate(c)), a);
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), a);
}

TEST(GpfaScenario, SnapshotsCarryTheVisitGrid) {
  for (GpfaGrid grid : {GpfaGrid::kArena3x3, GpfaGrid::kFixedSize}) {
    SimConfig c = small_arena(algorithm_index("gpfa"));
    c.params<GpfaParams>().grid = grid;
    c.run.max_time_s = 600.0;
    RunHooks hooks;
    hooks.sample_every_ticks = 16 * 100;
    LayerGrid last;
    hooks.on_sample = [&](const Snapshot& s) { last = s.layers.at(kGpfaHeatmap).grid; };
    const RunResult r = simulate(c, &hooks);
    const int cols = grid == GpfaGrid::kArena3x3 ? 3 : 4;  // 4 m arena: thirds, or 1 m cells
    EXPECT_EQ(last.cols, cols);
    EXPECT_EQ(last.rows, cols);
    EXPECT_EQ(last.counts.size(), static_cast<size_t>(cols * cols));
    std::int64_t total = 0;
    for (std::int32_t v : last.counts) total += v;
    EXPECT_GT(total, 0);
    bool has_extra = false;
    for (const auto& [key, value] : r.extras) has_extra |= key == "gpfa_cells_visited" && value > 0;
    EXPECT_TRUE(has_extra);
  }
}

double extra(const RunResult& r, std::string_view key) {
  for (const auto& [name, value] : r.extras)
    if (name == key) return value;
  ADD_FAILURE() << "no extra " << key;
  return 0.0;
}

/// Telemetry: trips by kind with CPFA's names plus grid_trips, robot time per state (all of it,
/// random_walk included), and when 50 / 90 / 100 % of the cells were first visited.
TEST(GpfaScenario, ExtrasCountTripsTimePerStateAndCellsVisitedOverTime) {
  SimConfig c = small_arena(algorithm_index("gpfa"));
  c.run.seed = 2;
  const RunResult r = simulate(c);
  ASSERT_TRUE(r.completion_s.has_value());
  const double grid_trips = extra(r, "grid_trips");
  EXPECT_GT(grid_trips, 0);
  EXPECT_GE(extra(r, "site_fidelity_trips") + extra(r, "pheromone_trips"), 0);
  // Every grid trip is a new cell or a resumed spiral.
  EXPECT_EQ(grid_trips, extra(r, "gpfa_cells_assigned") + extra(r, "gpfa_spiral_resumes"));
  EXPECT_EQ(extra(r, "gpfa_random_walks"), extra(r, "gpfa_spirals_finished"));
  EXPECT_LE(extra(r, "gpfa_spiral_pickups") + extra(r, "gpfa_travel_pickups") +
                extra(r, "gpfa_random_walk_pickups"),
            12);
  double robot_ticks = 0;
  for (std::string_view state : GpfaController::state_names())
    robot_ticks += extra(r, "robot_ticks_" + std::string(state));
  EXPECT_EQ(robot_ticks, 6.0 * static_cast<double>(r.ticks));
  EXPECT_GT(extra(r, "robot_ticks_spiralling"), 0);
  EXPECT_GT(extra(r, "robot_ticks_to_cell"), 0);
  const double half = extra(r, "gpfa_cells_50pct_s"), ninety = extra(r, "gpfa_cells_90pct_s"),
               all = extra(r, "gpfa_cells_100pct_s");
  EXPECT_EQ(extra(r, "gpfa_cells"), 9);
  if (extra(r, "gpfa_cells_visited") == 9) {
    EXPECT_LE(half, ninety);
    EXPECT_LE(ninety, all);
    EXPECT_LE(all, r.sim_time_s);
  } else {
    EXPECT_TRUE(std::isnan(all));
  }
  if (extra(r, "gpfa_cells_visited") >= 5) {
    EXPECT_GT(half, 0.0);
  } else {
    EXPECT_TRUE(std::isnan(half));
  }
  EXPECT_NEAR(extra(r, "gpfa_spiral_gap_m"), 4.0 / 3.0 / 2.0 / 5.0, 1e-12);  // 5 rings of 2/15 m
}

}  // namespace
}  // namespace sf
