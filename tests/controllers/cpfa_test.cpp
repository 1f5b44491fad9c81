// Every CPFA transition in isolation (cpfa-argos.md §1.3), on hand-built perceptions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/cpfa/cpfa_robot.h"
#include "sim/sim_config.h"

namespace sf {
namespace {

struct CpfaFixture : ::testing::Test {
  SimConfig config;
  CpfaConstants k;
  std::vector<Vec2> food;
  UniformGrid grid;
  CpfaRobot robot;
  Perception in;
  PheromoneList pheromones{0.03, 0.001};

  void SetUp() override {
    k = make_cpfa_constants(controller_context(config), config.params<CpfaParams>());
    robot.rng = Rng(42);
    in.clock = TickClock::at(8, 16);  // a half-second tick
    set_food({});
  }
  void set_food(std::vector<Vec2> items) {
    food = std::move(items);
    grid.rebuild(food, 0.5, {{-7, -7}, {7, 7}});
  }
  Command step() {
    Command out;
    ResourceSensor sensor(grid);
    in.resources = ResourceScan(sensor, in.position);
    cpfa_state_step(robot, CpfaStep{k, in, out}, in.in_nest ? &pheromones : nullptr);
    in.resources = {};
    return out;
  }
};

TEST_F(CpfaFixture, DepartingUninformedSwitchesToSearchingWithProbabilityPs) {
  config.params<CpfaParams>().prob_switch_to_search = 1.0;
  in.target = {3.0, 6.915};
  in.position = {0.5, 0.5};
  const Command out = step();
  EXPECT_EQ(robot.state, CpfaState::kSearching);
  EXPECT_TRUE(out.stop);
  ASSERT_TRUE(out.set_target);
  EXPECT_NEAR(distance(out.target, in.position), config.params<CpfaParams>().search_step_m, 1e-12);
  EXPECT_FALSE(out.heading_to_nest);
}

TEST_F(CpfaFixture, DepartingNeverSwitchesBeforeReachingTheNestCentre) {
  config.params<CpfaParams>().prob_switch_to_search = 1.0;
  in.target = kNestCentre;  // start-up target
  in.position = {0.5, 0.5};
  step();
  EXPECT_EQ(robot.state, CpfaState::kDeparting);
}

TEST_F(CpfaFixture, DepartingChecksOnlyOnHalfSecondTicks) {
  config.params<CpfaParams>().prob_switch_to_search = 1.0;
  in.target = {3.0, 6.915};
  in.clock = TickClock::at(9, 16);
  step();
  EXPECT_EQ(robot.state, CpfaState::kDeparting);
}

TEST_F(CpfaFixture, ReachingUninformedTargetPicksANewBoundaryPoint) {
  config.params<CpfaParams>().prob_switch_to_search = 0.0;
  in.position = in.target = kNestCentre;
  const Command out = step();
  ASSERT_TRUE(out.set_target);
  const double h = config.arena.forage_half_m();
  EXPECT_NEAR(std::max(std::abs(out.target.x), std::abs(out.target.y)), h, 1e-12);
  EXPECT_TRUE(out.heading_to_nest);  // the reference's no-noise flag
}

TEST_F(CpfaFixture, InformedArrivalStartsSearchingAtAnyTick) {
  robot.informed = true;
  robot.using_site_fidelity = true;
  in.clock = TickClock::at(9, 16);
  in.target = {2.0, 2.0};
  in.position = {2.0, 2.04};
  step();
  EXPECT_EQ(robot.state, CpfaState::kSearching);
  EXPECT_FALSE(robot.using_site_fidelity);
  EXPECT_EQ(robot.search_time, 0);
}

TEST_F(CpfaFixture, SearchingPicksUpFoodAndCountsLocalDensity) {
  robot.state = CpfaState::kSearching;
  in.position = {1.0, 1.0};
  set_food({{1.10, 1.0}, {1.0, 1.2}, {1.2, 1.2}, {3.0, 3.0}});
  const Command out = step();
  EXPECT_EQ(out.pickup, 0);
  EXPECT_EQ(robot.state, CpfaState::kSurveying);
  EXPECT_EQ(robot.resource_density, 3);  // the item + two within 0.283 m
  EXPECT_TRUE(robot.update_fidelity);
  EXPECT_EQ(robot.site_fidelity, in.position);
  EXPECT_TRUE(out.heading_to_nest);
}

TEST_F(CpfaFixture, SearchingIgnoresFoodBeyondDetectionRadius) {
  robot.state = CpfaState::kSearching;
  in.position = {1.0, 1.0};
  in.target = {5.0, 5.0};
  set_food({{1.14, 1.0}});
  EXPECT_EQ(step().pickup, -1);
}

TEST_F(CpfaFixture, SearchTargetCountsAsReachedWithinTheSquaredToleranceQuirk) {
  robot.state = CpfaState::kSearching;
  in.position = {0.0, 0.0};
  in.target = {0.2, 0.0};  // 0.2 m: reached under the quirk (0.04 < 0.05), not without it
  EXPECT_TRUE(step().set_target);
  config.params<CpfaParams>().squared_reached_quirk = false;
  EXPECT_FALSE(step().set_target);
}

TEST_F(CpfaFixture, SearchingGivesUpWithProbabilityPr) {
  config.params<CpfaParams>().prob_return_to_nest = 1.0;
  robot.state = CpfaState::kSearching;
  robot.update_fidelity = true;
  in.position = in.target = {2.0, 2.0};
  const Command out = step();
  EXPECT_EQ(robot.state, CpfaState::kReturning);
  EXPECT_FALSE(robot.update_fidelity);
  EXPECT_EQ(out.target, kNestCentre);
}

TEST_F(CpfaFixture, InformedSearchStepsOnlyAfterTheTargetIsTrulyReached) {
  config.params<CpfaParams>().prob_return_to_nest = 0.0;
  robot.state = CpfaState::kSearching;
  robot.informed = true;
  in.position = {0.0, 0.0};
  in.target = {0.1, 0.0};  // "reached" by the quirk, but not within 0.05 m
  EXPECT_FALSE(step().set_target);
  in.target = {0.03, 0.0};
  EXPECT_TRUE(step().set_target);
  EXPECT_EQ(robot.search_time, 1);
}

TEST_F(CpfaFixture, SurveyingTurnsThroughFiveHeadingsThenReturns) {
  robot.state = CpfaState::kSurveying;
  const double reference_half_pi = 3.14 / 2;
  for (int count = 0; count < 5; ++count) {
    in.heading_rad = count * reference_half_pi + 0.05;
    step();
    EXPECT_EQ(robot.survey_count, count + 1);
  }
  step();
  EXPECT_EQ(robot.state, CpfaState::kReturning);
  EXPECT_EQ(robot.survey_count, 0);
}

TEST_F(CpfaFixture, ReturningOutsideNestKeepsHeadingHome) {
  robot.state = CpfaState::kReturning;
  in.position = {1.0, 0.0};
  const Command out = step();
  EXPECT_EQ(out.target, kNestCentre);
  EXPECT_FALSE(out.deliver);
}

TEST_F(CpfaFixture, ReturningInNestDeliversLaysPheromoneAndUsesSiteFidelity) {
  config.params<CpfaParams>().rate_laying_pheromone = 1e-9;  // P(k; ~0) = 1: always lay
  config.params<CpfaParams>().rate_site_fidelity = 1e-9;     // always return to the site
  robot.state = CpfaState::kReturning;
  robot.holding_food = true;
  robot.update_fidelity = true;
  robot.resource_density = 2;
  robot.site_fidelity = {3.0, -2.0};
  in.in_nest = true;
  in.clock = TickClock::at(100, 16);
  const Command out = step();
  EXPECT_TRUE(out.deliver);
  ASSERT_EQ(pheromones.items().size(), 1u);
  EXPECT_EQ(pheromones.items()[0].position, robot.site_fidelity);
  EXPECT_EQ(pheromones.items()[0].created_s, 6.0);  // floored to whole seconds
  EXPECT_EQ(out.target, robot.site_fidelity);
  EXPECT_TRUE(robot.informed);
  EXPECT_EQ(robot.state, CpfaState::kDeparting);
}

TEST_F(CpfaFixture, ReturningWithoutFidelityFollowsAPheromoneWhenOneExists) {
  robot.state = CpfaState::kReturning;
  in.in_nest = true;
  pheromones.lay({-4.0, 1.0}, 0.0);
  const Command out = step();
  EXPECT_EQ(out.target, Vec2(-4.0, 1.0));
  EXPECT_TRUE(robot.informed);
}

TEST_F(CpfaFixture, ReturningWithNothingKnownDepartsUninformedToTheBoundary) {
  robot.state = CpfaState::kReturning;
  robot.informed = true;
  in.in_nest = true;
  const Command out = step();
  EXPECT_FALSE(robot.informed);
  EXPECT_NEAR(std::max(std::abs(out.target.x), std::abs(out.target.y)),
              config.arena.forage_half_m(), 1e-12);
}

TEST(Pheromones, PoissonCdfMatchesReferenceTable) {
  const double expected_sf[] = {0.074, 0.201, 0.383, 0.576, 0.742, 0.859, 0.931, 0.969, 0.988};
  for (int k = 1; k <= 9; ++k) EXPECT_NEAR(poisson_cdf(k, 4.27), expected_sf[k - 1], 6e-4);
  EXPECT_NEAR(poisson_cdf(1, 3.75), 0.112, 6e-4);
}

TEST(Pheromones, DecayPrunesAndRouletteIsWeightProportional) {
  PheromoneList list(0.03, 0.001);
  list.lay({1, 0}, 0.0);
  list.lay({2, 0}, 100.0);
  list.decay(100.0);
  ASSERT_EQ(list.items().size(), 2u);
  EXPECT_NEAR(list.items()[0].weight, std::exp(-3.0), 1e-12);
  Rng rng(5);
  int first = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) first += list.choose(rng)->x == 1.0;
  const double p_first = std::exp(-3.0) / (1.0 + std::exp(-3.0));
  EXPECT_NEAR(static_cast<double>(first) / n, p_first, 0.005);
  list.decay(100.0 + std::log(1000.0) / 0.03 + 1.0);  // both below the threshold
  EXPECT_TRUE(list.empty());
}

}  // namespace
}  // namespace sf
