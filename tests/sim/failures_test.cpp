// Robot failures in the world and in whole runs (docs/failures.md): a failed robot stops for
// good and stays an obstacle; its resource is dropped (and found again) or lost; the end test
// and completion count only resources that still exist; off means off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "config/result_json.h"
#include "motion/mover.h"
#include "sim/simulation.h"
#include "sim/world_state.h"
#include "world/world_params.h"

namespace sf {
namespace {

SimConfig small_arena() {
  SimConfig c;
  c.swarm.robots = 6;
  c.swarm.placement = Placement::kNest;
  c.arena.size_m = 4.0;
  c.resources.count = 12;
  c.run.max_time_s = 4000.0;
  return c;
}

/// The one robot of two that the schedule fails at tick 1, and the other.
std::pair<std::uint32_t, std::uint32_t> fail_one_of_two(WorldState& world) {
  world.advance_clock();
  world.fail_due_robots();
  EXPECT_EQ(world.live_robots(), 1u);
  const std::uint32_t dead = world.failed[0] ? 0 : 1;
  return {dead, 1 - dead};
}

SimConfig two_robots_one_fails_at_start() {
  SimConfig c;
  c.swarm.robots = 2;
  c.swarm.placement = Placement::kRandom;
  c.arena.size_m = 6.0;
  c.resources.count = 4;
  c.failures.scheduled_robots = 1;
  c.failures.scheduled_at_s = 0.0;
  return c;
}

TEST(Failures, AFailedRobotIsAnObstacleTheOthersSense) {
  const SimConfig config = two_robots_one_fails_at_start();
  WorldState world(config);
  const auto [dead, live] = fail_one_of_two(world);
  // The live robot right behind the failed one, facing it, within its IR ring's range.
  world.positions[dead] = {1.0, 1.0};
  world.headings_rad[dead] = 0.0;
  world.heading_dirs[dead] = {1.0, 0.0};
  world.positions[live] = {1.0 - 2.0 * kRobotRadius_m - 0.05, 1.0};
  world.headings_rad[live] = 0.0;
  world.heading_dirs[live] = {1.0, 0.0};
  world.move_robots();
  const Vec2 seen = world.proximity(live);
  EXPECT_GT(seen.norm_sq(), 0.0);
  EXPECT_GT(seen.x, 0.0);  // ahead of it
}

TEST(Failures, AFailedRobotIsABodyOthersCollideWith) {
  SimConfig config = two_robots_one_fails_at_start();
  config.motion.contact_model = ContactModel::kPush;
  WorldState world(config);
  const auto [dead, live] = fail_one_of_two(world);
  world.positions[dead] = {1.0, 1.0};
  world.positions[live] = {1.0 - 2.0 * kRobotRadius_m + 0.02, 1.0};  // overlapping
  world.move_robots();
  EXPECT_GE(std::sqrt(distance_sq(world.positions[dead], world.positions[live])),
            2.0 * kRobotRadius_m - 1e-9);
}

TEST(Failures, AFailedRobotDoesNotMoveAgainAndIsNotStepped) {
  SimConfig c = small_arena();
  c.run.max_time_s = 200.0;
  c.failures.scheduled_robots = 3;
  c.failures.scheduled_at_s = 40.0;
  RunHooks hooks;
  std::vector<Snapshot> samples;
  hooks.sample_every_ticks = 1;
  hooks.on_sample = [&](const Snapshot& s) { samples.push_back(s); };
  const RunResult r = simulate(c, &hooks);
  ASSERT_EQ(r.failures.size(), 3u);
  const double touching_m = 2.0 * kRobotRadius_m + 0.01;
  for (const FailureEvent& f : r.failures) {
    EXPECT_EQ(f.time_s, 40.0);
    const auto id = static_cast<std::size_t>(f.robot);
    Vec2 was = f.position;
    int still = 0;
    for (const Snapshot& s : samples) {
      const RobotSnapshot& robot = s.robots[id];
      EXPECT_EQ(robot.failed, s.time_s >= 40.0);
      if (s.time_s < 40.0) continue;
      EXPECT_FALSE(robot.carrying);
      if (robot.position == was) {
        ++still;
        continue;
      }
      // It has no drive any more: only another robot pushing it can move it.
      bool pushed = false;
      for (std::size_t k = 0; k < s.robots.size(); ++k)
        pushed |=
            k != id && distance_sq(s.robots[k].position, robot.position) < touching_m * touching_m;
      EXPECT_TRUE(pushed) << "robot " << f.robot << " moved at " << s.time_s;
      was = robot.position;
    }
    EXPECT_GT(still, 1000);
    for (const ResourceEvent& e : r.events) {
      if (e.robot == f.robot) {
        EXPECT_LT(e.time_s, 40.0);  // no pickup or delivery after
      }
    }
  }
}

TEST(Failures, ADroppedResourceLiesInFrontOfTheRobotAndAnotherCanPickItUp) {
  const SimConfig config = two_robots_one_fails_at_start();
  WorldState world(config);
  for (std::uint32_t robot : {0u, 1u}) {
    Command pickup;
    pickup.pickup = static_cast<std::int32_t>(robot);
    world.apply(robot, pickup);
  }
  ASSERT_FALSE(world.resource_grid.contains(0));
  ASSERT_FALSE(world.resource_grid.contains(1));
  const auto [dead, live] = fail_one_of_two(world);
  ASSERT_EQ(world.failures.size(), 1u);
  const FailureEvent& f = world.failures[0];
  EXPECT_EQ(f.carry, FailedCarry::kDropped);
  EXPECT_EQ(f.resource, static_cast<std::int32_t>(dead));
  EXPECT_EQ(world.carried[dead], -1);
  EXPECT_EQ(world.carried[live], static_cast<std::int32_t>(live));  // the other keeps its own
  EXPECT_TRUE(world.resource_grid.contains(dead));
  EXPECT_FALSE(world.resource_grid.contains(live));
  EXPECT_EQ(world.resource_grid.live_count(), 3u);
  EXPECT_NEAR(std::sqrt(distance_sq(f.resource_position, f.position)),
              kRobotRadius_m + config.resources.item_radius_m, 1e-12);
  // A robot touching the failed one's front senses and picks up the resource.
  const Vec2 beside = f.resource_position + Vec2{0.0, kRobotRadius_m};
  EXPECT_EQ(world.resource_sensor.first_within(beside, 0.13), static_cast<std::int32_t>(dead));
  Command deliver;
  deliver.deliver = true;
  world.apply(live, deliver);
  Command pickup;
  pickup.pickup = static_cast<std::int32_t>(dead);
  world.apply(live, pickup);
  EXPECT_EQ(world.carried[live], static_cast<std::int32_t>(dead));
  EXPECT_FALSE(world.resource_grid.contains(dead));
}

/// Half the swarm fails at `at_s`: some of those robots carry a resource.
SimConfig half_fails(std::int64_t seed, double at_s, CarriedOnFailure carried) {
  SimConfig c = small_arena();
  c.run.seed = seed;
  c.failures.scheduled_robots = 3;
  c.failures.scheduled_at_s = at_s;
  c.failures.carried = carried;
  return c;
}

TEST(Failures, DroppedResourcesAreFoundAndDeliveredInRuns) {
  int found_again = 0;
  for (std::int64_t seed = 1; seed <= 3; ++seed) {
    const SimConfig c = half_fails(seed, 60.0 * static_cast<double>(seed), CarriedOnFailure::kDrop);
    const RunResult r = simulate(c);
    for (const FailureEvent& f : r.failures) {
      if (f.carry != FailedCarry::kDropped) continue;
      for (const ResourceEvent& e : r.events)
        found_again += e.kind == EventKind::kPickup && e.resource == f.resource &&
                       e.time_s > f.time_s && e.robot != f.robot;
    }
    if (r.completion_s) {
      EXPECT_EQ(r.collected, r.resources);  // drop loses nothing
    }
  }
  EXPECT_GT(found_again, 0);
}

TEST(Failures, LoseEndsAnAllDeliveredRunWithoutTheLostResource) {
  int runs_with_losses = 0;
  for (std::int64_t seed = 1; seed <= 3; ++seed) {
    const SimConfig c = half_fails(seed, 60.0 * static_cast<double>(seed), CarriedOnFailure::kLose);
    const RunResult r = simulate(c);
    const auto lost = std::count_if(r.failures.begin(), r.failures.end(),
                                    [](const auto& f) { return f.carry == FailedCarry::kLost; });
    if (lost == 0) continue;
    ++runs_with_losses;
    ASSERT_TRUE(r.completion_s.has_value()) << seed;
    EXPECT_EQ(r.collected + lost, r.resources);
    EXPECT_DOUBLE_EQ(*r.completion_s, r.sim_time_s);
    const auto extra = std::find_if(r.extras.begin(), r.extras.end(),
                                    [](const auto& e) { return e.first == "resources_lost"; });
    ASSERT_NE(extra, r.extras.end());
    EXPECT_EQ(extra->second, static_cast<double>(lost));
  }
  EXPECT_GT(runs_with_losses, 0);
}

TEST(Failures, ARunEndsWhenEveryRobotHasFailedUnfinished) {
  SimConfig c = small_arena();
  c.failures.scheduled_robots = c.swarm.robots;
  c.failures.scheduled_at_s = 30.0;
  const RunResult r = simulate(c);
  EXPECT_EQ(r.failures.size(), 6u);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 30.0);
  EXPECT_FALSE(r.completion_s.has_value());
}

TEST(Failures, RunsWithFailuresAreDeterministic) {
  SimConfig c = small_arena();
  c.failures.rate_per_hour = 6.0;
  c.failures.scheduled_robots = 2;
  c.failures.scheduled_at_s = 100.0;
  const RunResult a = simulate(c), b = simulate(c);
  EXPECT_FALSE(a.failures.empty());
  EXPECT_EQ(run_result_json(c, a), run_result_json(c, b));
  c.run.seed = 2;
  EXPECT_NE(run_result_json(c, simulate(c)), run_result_json(c, a));
}

TEST(Failures, OffGivesTheResultsOfAConfigWithoutTheSection) {
  for (int algorithm = 0; algorithm < static_cast<int>(Registry::size); ++algorithm) {
    SimConfig plain = small_arena();
    plain.swarm.algorithm = algorithm;
    plain.run.max_time_s = 600.0;
    SimConfig off = plain;  // every failures key set but the two that turn it on
    off.failures.carried = CarriedOnFailure::kLose;
    off.failures.scheduled_at_s = 10.0;
    const RunResult a = simulate(plain), b = simulate(off);
    EXPECT_TRUE(b.failures.empty());
    // Printed with the same config, so only results can differ.
    EXPECT_EQ(run_result_json(plain, a), run_result_json(plain, b)) << algorithm;
  }
}

}  // namespace
}  // namespace sf
