// The mover phase of WorldState (batched by phase, quiet movers without branches) against the
// plain per-robot loop it replaces, on a crowded swarm with random targets.
#include "sim/world_state.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/rng.h"
#include "motion/mover.h"
#include "world/world_params.h"

namespace sf {
namespace {

/// Gives some robots a new random target (same draws for every world given the same rng).
void retarget_some(WorldState& world, Rng& rng) {
  for (std::uint32_t i = 0; i < world.robot_count(); ++i) {
    if (rng.uniform01() > 0.02) continue;
    Command command;
    command.go_to({rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)}, rng.below(2) == 0);
    world.apply(i, command);
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(WorldState, BatchedMoversEqualThePerRobotLoop) {
  SimConfig config;
  config.swarm.robots = 40;  // crowded nest: contacts, sensing and avoidance every tick
  config.arena.size_m = 6.0;
  config.resources.count = 4;
  WorldState batched(config), reference(config);
  const MoverConstants& mover = batched.mover();
  Rng targets_a(5), targets_b(5);
  std::int64_t avoidance = 0;
  for (int tick = 0; tick < 3000; ++tick) {
    for (WorldState* world : {&batched, &reference}) {
      world->advance_clock();
      world->move_robots();
    }
    retarget_some(batched, targets_a);
    retarget_some(reference, targets_b);
    batched.step_movers();
    for (std::uint32_t i = 0; i < reference.robot_count(); ++i) {
      mover_step(reference.movers[i], mover, reference.positions[i], reference.headings_rad[i],
                 reference.proximity(i));
    }
    for (std::uint32_t i = 0; i < batched.robot_count(); ++i) {
      ASSERT_TRUE(same_bits(batched.positions[i].x, reference.positions[i].x)) << tick << " " << i;
      ASSERT_TRUE(same_bits(batched.positions[i].y, reference.positions[i].y)) << tick << " " << i;
      ASSERT_TRUE(same_bits(batched.headings_rad[i], reference.headings_rad[i]))
          << tick << " " << i;
      ASSERT_EQ(batched.movers[i].ticks_left, reference.movers[i].ticks_left) << tick << " " << i;
    }
  }
  for (const auto& m : batched.movers) avoidance += m.collisions;
  EXPECT_GT(avoidance, 100);  // the crowd really exercised collision avoidance
}

}  // namespace
}  // namespace sf
