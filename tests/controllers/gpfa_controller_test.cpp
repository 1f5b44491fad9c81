// GPFA's robot and nest on hand-built perceptions: the grid trip, the spiral, reporting the
// trajectory at the nest, resuming a spiral cut short by a pickup; and whole small runs.
#include "controllers/gpfa/gpfa_controller.h"

#include <gtest/gtest.h>

#include <vector>

#include "controller_harness.h"
#include "experiment/result_json.h"
#include "sim/simulation.h"

namespace sf {
namespace {

struct GpfaFixture : ControllerHarness<GpfaController> {
  void SetUp() override {
    config.swarm.algorithm = Algorithm::kGpfa;
    config.cpfa.rate_site_fidelity = 100.0;     // P(k; 100) ~ 0: never site fidelity
    config.cpfa.rate_laying_pheromone = 100.0;  // never a pheromone
    set_food({});
    advance(0);
  }
};

TEST_F(GpfaFixture, FirstTripGoesToACellOfTheNestBlockAndSpiralsThere) {
  GpfaController c(config, 1);
  GpfaNest nest(config);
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
  EXPECT_NEAR(spiral.target.x, out.target.x, 1e-12);
  EXPECT_NEAR(spiral.target.y, out.target.y + config.gpfa.spiral_gap_m, 1e-12);
}

TEST_F(GpfaFixture, AnEmptySpiralIsReportedAndCountsItsCellOnly) {
  GpfaController c(config, 1);
  GpfaNest nest(config);
  in.position = {0.0, 0.0};
  const Vec2 cell_centre = step(c, nest).target;
  follow(c, nest, [&] { return state(c) == "returning"; });
  ASSERT_EQ(state(c), "returning");  // the spiral ended without a find: home to report
  const std::int32_t points = static_cast<std::int32_t>(c.trajectory(0).size());
  EXPECT_GE(points, 8);  // a ~60 s spiral sampled every 5 s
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

TEST_F(GpfaFixture, APickupCutsTheSpiralWhichTheNextTripResumes) {
  GpfaController c(config, 1);
  GpfaNest nest(config);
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
  config.gpfa.cell_size_m = 3.0;  // 5 columns: the last ones extend past the arena edge
  GpfaNest nest(config);
  const double h = config.arena.forage_half_m();
  for (Vec2 ref : {Vec2{6.9, 6.9}, Vec2{-6.9, 6.9}, Vec2{6.9, -6.9}, Vec2{0, 0}}) {
    for (int k = 0; k < 20; ++k) {
      const Vec2 t = nest.choose_target(ref);
      EXPECT_LE(std::abs(t.x), h);
      EXPECT_LE(std::abs(t.y), h);
    }
  }
}

SimConfig small_arena(Algorithm algorithm) {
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
    SimConfig c = small_arena(Algorithm::kGpfa);
    c.run.seed = seed;
    const RunResult r = simulate(c);
    EXPECT_EQ(r.collected, 12) << seed;
    ASSERT_TRUE(r.completion_s.has_value()) << seed;
  }
}

TEST(GpfaScenario, SameSeedSameRunDifferentSeedDifferentRun) {
  SimConfig c = small_arena(Algorithm::kGpfa);
  const std::string a = run_result_json(c, simulate(c));
  EXPECT_EQ(run_result_json(c, simulate(c)), a);
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), a);
}

TEST(GpfaScenario, SnapshotsCarryTheVisitGrid) {
  SimConfig c = small_arena(Algorithm::kGpfa);
  c.run.max_time_s = 600.0;
  RunHooks hooks;
  hooks.sample_every_ticks = 16 * 100;
  VisitGridSnapshot last;
  hooks.on_sample = [&](const Snapshot& s) { last = s.visit_grid; };
  const RunResult r = simulate(c, &hooks);
  EXPECT_EQ(last.cols, 4);
  EXPECT_EQ(last.rows, 4);
  EXPECT_EQ(last.visits.size(), 16u);
  std::int64_t total = 0;
  for (std::int32_t v : last.visits) total += v;
  EXPECT_GT(total, 0);
  bool has_extra = false;
  for (const auto& [key, value] : r.extras) has_extra |= key == "gpfa_cells_visited" && value > 0;
  EXPECT_TRUE(has_extra);
}

}  // namespace
}  // namespace sf
