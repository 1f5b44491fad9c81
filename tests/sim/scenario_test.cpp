// Whole runs on tiny configurations: outcomes, determinism, and seed sensitivity.
#include <gtest/gtest.h>

#include "config/config.h"
#include "config/result_json.h"
#include "sim/simulation.h"

namespace sf {
namespace {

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

TEST(Scenario, CpfaCollectsEveryResourceOfASmallArena) {
  const RunResult r = simulate(small_arena(algorithm_index("cpfa")));
  EXPECT_EQ(r.collected, 12);
  EXPECT_EQ(r.picked_up, 12);
  ASSERT_TRUE(r.completion_s.has_value());
  ASSERT_TRUE(r.pickup_milestones_s[9].has_value());
  EXPECT_LE(*r.pickup_milestones_s[9], *r.completion_s);
  for (int k = 1; k < kMilestoneCount; ++k)
    EXPECT_LE(*r.pickup_milestones_s[k - 1], *r.pickup_milestones_s[k]);
}

TEST(Scenario, LastPickupEndConditionStopsAtTheLastPickup) {
  SimConfig c = small_arena(algorithm_index("cpfa"));
  c.run.end_condition = EndCondition::kLastPickup;
  const RunResult r = simulate(c);
  EXPECT_EQ(r.picked_up, 12);
  EXPECT_DOUBLE_EQ(r.sim_time_s, *r.last_pickup_s);
  EXPECT_LT(r.collected, 12);
}

TEST(Scenario, SameSeedGivesIdenticalResultsDifferentSeedsDiffer) {
  SimConfig c = small_arena(algorithm_index("cpfa"));
  const std::string a = run_result_json(c, simulate(c));
  const std::string b = run_result_json(c, simulate(c));
  EXPECT_EQ(a, b);
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), a);
}

TEST(Scenario, TimeLimitEndsTheRun) {
  SimConfig c = small_arena(algorithm_index("cpfa"));
  c.run.max_time_s = 30.0;
  const RunResult r = simulate(c);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 30.0);
  EXPECT_FALSE(r.completion_s.has_value());
}

TEST(Scenario, MilestonesFollowTheTenthsRule) {
  const std::vector<double> t = {1, 2, 3, 4, 5};
  const Milestones m = compute_milestones(t, 5);
  EXPECT_EQ(*m[0], 1.0);  // 10 * 1 >= 1 * 5
  EXPECT_EQ(*m[1], 1.0);
  EXPECT_EQ(*m[2], 2.0);  // 10 * 2 >= 3 * 5
  EXPECT_EQ(*m[9], 5.0);
  const Milestones partial = compute_milestones({1.0}, 48);
  EXPECT_FALSE(partial[0].has_value());  // 5 of 48 needed for 10%
}

}  // namespace
}  // namespace sf
