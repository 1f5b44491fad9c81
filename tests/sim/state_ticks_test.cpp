// Robot time per controller state (telemetry): the transition counter, and whole runs whose
// per-state totals add up to robots x ticks for every algorithm.
#include "sim/state_ticks.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sim/simulation.h"

namespace sf {
namespace {

TEST(StateTicks, EachTickCountsForTheStateTheRobotStartedItIn) {
  const std::uint8_t initial[] = {0, 1};
  StateTicks t(3, initial);
  t.note(0, 0, 1);  // no change
  t.note(0, 2, 3);  // ticks 1..3 in state 0, from tick 4 in state 2
  t.note(1, 1, 2);
  t.note(1, 0, 5);  // ticks 1..5 in state 1
  const auto totals = t.totals(10);
  EXPECT_EQ(totals[0], 3 + 5);  // robot 0: 1..3; robot 1: 6..10
  EXPECT_EQ(totals[1], 5);
  EXPECT_EQ(totals[2], 7);  // robot 0: 4..10
  EXPECT_EQ(totals[0] + totals[1] + totals[2], 2 * 10);
}

TEST(StateTicks, ExtrasNameEveryStateWithUnderscores) {
  const std::uint8_t initial[] = {1};
  StateTicks t(2, initial);
  const std::string_view names[] = {"to-cell", "spiralling"};
  std::vector<std::pair<std::string, double>> extras;
  t.append_extras(names, 4, extras);
  ASSERT_EQ(extras.size(), 2u);
  EXPECT_EQ(extras[0], (std::pair<std::string, double>{"robot_ticks_to_cell", 0.0}));
  EXPECT_EQ(extras[1], (std::pair<std::string, double>{"robot_ticks_spiralling", 4.0}));
}

TEST(StateTicks, EveryAlgorithmsStateTimesAddUpToRobotsTimesTicks) {
  for (int a = 0; a < static_cast<int>(Registry::size); ++a) {
    SimConfig c;
    c.swarm.algorithm = a;
    c.swarm.robots = 6;
    c.swarm.placement = Placement::kNest;
    c.arena.size_m = 4.0;
    c.resources.count = 12;
    c.run.max_time_s = 600.0;
    const RunResult r = simulate(c);
    double total = 0.0;
    int states = 0;
    std::map<std::string, double> extras(r.extras.begin(), r.extras.end());
    for (const auto& [name, value] : r.extras)
      if (name.rfind("robot_ticks_", 0) == 0) total += value, ++states;
    EXPECT_GE(states, 4) << Registry::names[static_cast<std::size_t>(a)];
    EXPECT_EQ(total, 6.0 * static_cast<double>(r.ticks))
        << Registry::names[static_cast<std::size_t>(a)];
    EXPECT_TRUE(extras.count("contact_robot_s"));
    EXPECT_TRUE(extras.count("carry_median_s"));
  }
}

TEST(StateTicks, CpfaCountsItsTripsAsTheReferenceDoes) {
  SimConfig c;
  c.resources.distribution = Distribution::kClustered;
  c.run.max_time_s = 3000.0;
  const RunResult r = simulate(c);
  std::map<std::string, double> e(r.extras.begin(), r.extras.end());
  // Every delivery is followed by one departure choice: site fidelity, pheromone or random;
  // give-ups add random-or-informed departures too, so trips >= deliveries.
  EXPECT_GE(e.at("site_fidelity_trips") + e.at("pheromone_trips") + e.at("random_trips"),
            static_cast<double>(r.collected));
  EXPECT_GT(e.at("pheromones_laid"), 0.0);  // clustered resources: dense finds lay pheromones
  EXPECT_GT(e.at("site_fidelity_trips"), 0.0);
  EXPECT_LE(e.at("pheromones_laid"), static_cast<double>(r.collected));
}

}  // namespace
}  // namespace sf
