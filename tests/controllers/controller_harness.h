#pragma once
// A test fixture that drives one robot of a controller on hand-built perceptions: resources on
// the floor, the clock, one controller step, and following the targets it sets in a straight
// line at the drive speed (no mover, no other robots).
#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "sim/sim_config.h"
#include "spatial/uniform_grid.h"
#include "world/world_params.h"

namespace sf {

template <class Controller>
struct ControllerHarness : ::testing::Test {
  using Nest = typename Controller::Nest;

  SimConfig config;
  std::vector<Vec2> food;
  UniformGrid grid;
  Perception in;
  std::int64_t tick = 0;
  std::uint32_t robot = 0;  ///< the robot that step() drives
  int follow_budget_ticks = 200000;

  void set_food(std::vector<Vec2> items) {
    food = std::move(items);
    grid.rebuild(food, 0.5, {{-7, -7}, {7, 7}});
  }
  void advance(std::int64_t ticks) {
    tick += ticks;
    in.clock = TickClock::at(tick, 16);
  }
  /// One controller step on `in`; the target it sets becomes the perceived target.
  Command step(Controller& c, Nest& nest) {
    Command out;
    ResourceSensor sensor(grid);
    in.resources = ResourceScan(sensor, in.position);
    in.in_nest = in.position.norm_sq() < kNestRadius_m * kNestRadius_m;
    c.step(robot, in, in.in_nest ? &nest : nullptr, out);
    if (out.set_target) in.target = out.target;
    in.resources = {};
    return out;
  }
  /// Moves the robot straight at its target at 0.16 m/s (heading along the motion), one tick at
  /// a time, until `done` (or follow_budget_ticks run out).
  template <class Done>
  void follow(Controller& c, Nest& nest, Done done) {
    constexpr double kStepM = 0.16 / 16.0;
    for (int n = 0; n < follow_budget_ticks && !done(); ++n) {
      const Vec2 to = in.target - in.position;
      if (to.norm() > 0.0) in.heading_rad = to.angle();
      in.position = to.norm() <= kStepM ? in.target : in.position + to * (kStepM / to.norm());
      advance(1);
      step(c, nest);
    }
  }
  std::string_view state(const Controller& c) {
    return Controller::state_names()[c.state_index(robot)];
  }
};

}  // namespace sf
