// DDSA's robot on hand-built perceptions: the interlocking spiral it follows, leaving it for a
// delivery and resuming where it left, and what it does once the spiral has left the arena;
// and whole small runs.
#include "controllers/ddsa/ddsa_controller.h"

#include <gtest/gtest.h>

#include <vector>

#include "config/result_json.h"
#include "controller_harness.h"
#include "from_config.h"
#include "sim/sim_config.h"
#include "sim/simulation.h"

namespace sf {
namespace {

struct DdsaFixture : ControllerHarness<DdsaController> {
  void SetUp() override {
    config.swarm.algorithm = algorithm_index("ddsa");
    config.swarm.robots = 3;
    follow_budget_ticks = 400000;
    set_food({});
    advance(0);
  }
};

TEST_F(DdsaFixture, EachRobotStartsItsOwnInterlockingSpiralAtTheNest) {
  const ControllerContext ctx = test::context_for(config, 3);
  DdsaController c = make_controller<DdsaController>(ctx, config);
  DdsaNest nest = c.make_nest(ctx);
  for (robot = 0; robot < 3; ++robot) {
    in.position = {0.5, 0.5};
    in.target = {};
    const Command go = step(c, nest);
    EXPECT_EQ(state(c), "to_spiral");
    ASSERT_TRUE(go.set_target);
    EXPECT_EQ(go.target, kNestCentre);
    EXPECT_TRUE(go.heading_to_nest);
    in.position = kNestCentre;
    advance(1);
    const Command first = step(c, nest);
    EXPECT_EQ(state(c), "spiralling");
    ASSERT_TRUE(first.set_target);
    // Robot i (1-based) first drives i gaps north.
    EXPECT_NEAR(first.target.x, 0.0, 1e-12);
    EXPECT_NEAR(first.target.y, (robot + 1) * config.params<DdsaParams>().gap_m, 1e-12);
    EXPECT_EQ(c.robot(robot).spiral.robots, 3);
    EXPECT_EQ(c.robot(robot).spiral.robot_index, robot + 1);
  }
}

TEST_F(DdsaFixture, AfterADeliveryTheRobotResumesItsSpiralWhereItPickedUp) {
  const ControllerContext ctx = test::context_for(config, 3);
  DdsaController c = make_controller<DdsaController>(ctx, config);
  DdsaNest nest = c.make_nest(ctx);
  in.position = kNestCentre;
  step(c, nest);
  advance(1);
  step(c, nest);
  ASSERT_EQ(state(c), "spiralling");
  // Robot 1 of 3: legs 1, 1, 2, 2, then 5 north at x = -1 gap. Put an item on that leg.
  const double g = config.params<DdsaParams>().gap_m;
  set_food({{-g, 1.5 * g}});
  follow(c, nest, [&] { return c.robot(robot).cpfa.holding_food; });
  ASSERT_TRUE(c.robot(robot).cpfa.holding_food);
  EXPECT_EQ(state(c), "returning");  // no survey in DDSA
  const Vec2 pickup_at = in.position;
  const Vec2 next_waypoint = c.robot(robot).spiral.waypoint();
  EXPECT_NEAR(next_waypoint.x, -g, 1e-12);
  EXPECT_NEAR(next_waypoint.y, 4 * g, 1e-12);
  set_food({});
  follow(c, nest, [&] { return !c.robot(robot).cpfa.holding_food; });
  EXPECT_TRUE(in.in_nest);
  EXPECT_EQ(state(c), "to_spiral");
  follow(c, nest, [&] { return state(c) == "spiralling"; });
  EXPECT_LE(distance(in.position, pickup_at), config.motion.target_distance_tolerance_m);
  EXPECT_EQ(in.target, next_waypoint);
}

TEST_F(DdsaFixture, OnceTheSpiralLeavesTheArenaTheRobotFallsBackToCpfaSearch) {
  config.arena.size_m = 1.5;  // forage square +-0.665 m: a few circuits only
  const ControllerContext ctx = test::context_for(config, 3);
  DdsaController c = make_controller<DdsaController>(ctx, config);
  DdsaNest nest = c.make_nest(ctx);
  in.position = kNestCentre;
  follow(c, nest, [&] { return state(c) == "fallback_searching"; });
  EXPECT_EQ(state(c), "fallback_searching");
  EXPECT_TRUE(c.robot(robot).spiral.finished());
  EXPECT_FALSE(c.robot(robot).cpfa.informed);
}

TEST_F(DdsaFixture, RestartRunsTheSpiralAgainFromTheNest) {
  config.arena.size_m = 1.5;
  config.params<DdsaParams>().after_spiral = DdsaAfterSpiral::kRestart;
  const ControllerContext ctx = test::context_for(config, 3);
  DdsaController c = make_controller<DdsaController>(ctx, config);
  DdsaNest nest = c.make_nest(ctx);
  in.position = kNestCentre;
  follow(c, nest, [&] { return c.robot(robot).spiral.waypoints_reached > 0; });
  follow(c, nest, [&] { return c.robot(robot).spiral.waypoints_reached == 0; });
  EXPECT_EQ(state(c), "to_spiral");
  EXPECT_EQ(in.target, kNestCentre);
  EXPECT_FALSE(c.robot(robot).spiral.finished());
}

SimConfig small_arena() {
  SimConfig c;
  c.swarm.algorithm = algorithm_index("ddsa");
  c.swarm.robots = 6;
  c.swarm.placement = Placement::kNest;
  c.arena.size_m = 4.0;
  c.resources.count = 12;
  c.run.max_time_s = 4000.0;
  return c;
}

TEST(DdsaScenario, CollectsEveryResourceOfASmallArenaWithEitherFallback) {
  for (DdsaAfterSpiral after : {DdsaAfterSpiral::kCpfa, DdsaAfterSpiral::kRestart})
    for (std::int64_t seed : {1, 2, 3}) {
      SimConfig c = small_arena();
      c.params<DdsaParams>().after_spiral = after;
      c.run.seed = seed;
      const RunResult r = simulate(c);
      EXPECT_EQ(r.collected, 12) << seed;
      EXPECT_TRUE(r.completion_s.has_value()) << seed;
    }
}

TEST(DdsaScenario, SameSeedSameRunDifferentSeedDifferentRun) {
  SimConfig c = small_arena();
  const std::string a = run_result_json(c, simulate(c));
  EXPECT_EQ(run_result_json(c, simulate(c)), a);
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), a);
}

}  // namespace
}  // namespace sf
