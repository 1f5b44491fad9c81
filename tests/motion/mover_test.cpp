#include "motion/mover.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/angle.h"
#include "motion/physics.h"

namespace sf {
namespace {

struct MoverFixture : ::testing::Test {
  MotionParams params;
  MoverConstants c = make_mover_constants(params, 16.0, 6.915);
  MoverState m;
  Rng rng{1};
  Vec2 position{0.0, 0.0};
  double heading = 0.0;
  TickMotionTable motions = make_tick_motion_table(c, 1.0 / 16.0, 0.14);
  Primitive applied = Primitive::kStop;  ///< what the body moved with last tick

  /// The drive model (and anything else in params) changed: derive the constants again.
  void remake() {
    c = make_mover_constants(params, 16.0, 6.915);
    motions = make_tick_motion_table(c, 1.0 / 16.0, 0.14);
  }

  /// Runs the mover for one tick and integrates its output (no obstacles).
  void tick(Vec2 obstacle = {}) {
    mover_step(m, c, position, heading, obstacle);
    Vec2 p[1] = {position};
    double h[1] = {heading};
    Vec2 dir[1] = {Vec2::from_polar(1.0, heading)};
    const MoverState movers[1] = {m};
    Primitive last[1] = {applied};
    integrate_primitives(p, h, dir, movers, last, motions);
    position = p[0];
    heading = h[0];
    applied = last[0];
  }
};

TEST_F(MoverFixture, PrimitiveDurationsFollowTheReferenceRounding) {
  EXPECT_EQ(forward_ticks(c, 0.08), 8);  // 16 tps * 8 cm / 16 cm/s
  EXPECT_EQ(turn_ticks(c, 90.0), 19);    // ceil(16 * 0.105 * 90 / 8) = ceil(18.9)
  EXPECT_EQ(forward_ticks(c, 0.081), 9);
}

TEST_F(MoverFixture, ForwardStepTakesTwoIdleTicksThenCoastsOneExtraTick) {
  params.drive_model = DriveModel::kIdeal;
  remake();
  mover_set_target(m, c, {0.08, 0.0}, false, position, rng);
  int moving = 0, idle_before = 0;
  for (int t = 0; t < 20; ++t) {
    tick();
    const bool moves = mover_wheels(m, c).left_mps != 0.0;
    if (moves) ++moving;
    if (!moves && moving == 0) ++idle_before;
    if (!moves && moving > 0) break;
  }
  EXPECT_EQ(idle_before, 2);
  EXPECT_EQ(moving, 9);  // 8 planned + 1 coast tick
  EXPECT_NEAR(position.x, 0.09, 1e-12);
}

TEST_F(MoverFixture, TurnUnderRotatesWithTheReferenceConstant) {
  params.drive_model = DriveModel::kIdeal;
  params.coast_tick_turns = false;
  remake();
  mover_set_target(m, c, {0.0, 1.0}, false, position, rng);  // 90 degrees left
  for (int t = 0; t < 2 + 19; ++t) tick();                   // plan, pop, 19 ticks
  EXPECT_NEAR(rad_to_deg(heading), 19 * 0.0625 * 0.16 / 0.14 * 180.0 / kPi, 1e-9);
  EXPECT_LT(rad_to_deg(heading), 90.0 - 5.0);  // ~82 degrees, corrected by re-planning
  for (int t = 0; t < 200; ++t) tick();
  EXPECT_NEAR(position.y, 1.0, 0.06);
}

TEST_F(MoverFixture, ObstacleInFrontConeStartsAvoidanceTurnAwayFromIt) {
  mover_set_target(m, c, {1.0, 0.0}, false, position, rng);
  // Obstacle slightly to the right of straight ahead: turn left.
  mover_step(m, c, position, heading, Vec2::from_polar(0.1, deg_to_rad(-10.0)));
  EXPECT_EQ(m.current, Primitive::kTurnLeft);
  EXPECT_EQ(m.ticks_left + 1, turn_ticks(c, 47.5));
  EXPECT_EQ(m.collisions, 1);
  ASSERT_EQ(m.queue_size, 1);
  EXPECT_EQ(m.queue[0].kind, Primitive::kForward);
  // Obstacle to the left -> turn right.
  MoverState other;
  mover_step(other, c, position, heading, Vec2::from_polar(0.1, deg_to_rad(20.0)));
  EXPECT_EQ(other.current, Primitive::kTurnRight);
}

TEST_F(MoverFixture, ObstacleOutsideConeIsIgnored) {
  mover_set_target(m, c, {1.0, 0.0}, false, position, rng);
  mover_step(m, c, position, heading, Vec2::from_polar(0.1, deg_to_rad(60.0)));
  EXPECT_EQ(m.collisions, 0);
}

TEST_F(MoverFixture, TargetOutsideForageSquareBecomesPositionWithRightTurn) {
  position = {6.8, 0.0};
  mover_set_target(m, c, {7.0, 0.0}, false, position, rng);
  EXPECT_EQ(m.target, position);
  EXPECT_EQ(m.current, Primitive::kTurnRight);
}

/// 0.108 rad: a coasting turn's 3-tick minimum (0.214 rad) overshoots to -0.106 and back.
bool drives_off_with_heading_error(MoverFixture& f, double error_rad) {
  const double bearing = 2.398;
  f.heading = bearing - error_rad;
  mover_set_target(f.m, f.c, f.position + Vec2::from_polar(5.0, bearing), true, f.position, f.rng);
  for (int t = 0; t < 60; ++t) f.tick();
  return distance(f.position, {0, 0}) > 0.3;
}

TEST_F(MoverFixture, CoastingTurnsTrapIdealBodiesButNotDynamics2dOnes) {
  // The reference's coast tick on turns (default) with the dynamics2d drive: converges.
  EXPECT_TRUE(drives_off_with_heading_error(*this, 0.108));
}

TEST_F(MoverFixture, CoastingTurnsWithIdealKinematicsOscillateForever) {
  params.drive_model = DriveModel::kIdeal;
  remake();
  EXPECT_FALSE(drives_off_with_heading_error(*this, 0.108));  // the limit cycle
  params.coast_tick_turns = false;
  remake();
  EXPECT_TRUE(drives_off_with_heading_error(*this, 0.108));
}

TEST_F(MoverFixture, ASingleReadingOnTheLeftConeEdgeSensorFiresButOnTheRightOneDoesNot) {
  // ARGoS rounds the collision angle of sensor 2 (+37.5 deg) to 37.49999999999999 (inside the
  // closed cone) and of sensor 21 (-37.5 deg) to -37.50000000000001 (outside).
  const double spacing = kPi / 12.0;
  const auto sensor = [&](int k) {
    double a = spacing * 0.5 + k * spacing;
    if (a > kPi) a -= 2.0 * kPi;
    return Vec2{std::cos(a), std::sin(a)} * (0.31 / 24.0);
  };
  mover_set_target(m, c, {1.0, 0.0}, false, position, rng);
  mover_step(m, c, position, heading, sensor(2));
  EXPECT_EQ(m.collisions, 1);
  EXPECT_EQ(m.current, Primitive::kTurnRight);
  EXPECT_EQ(m.ticks_left + 1, turn_ticks(c, 75.0));
  MoverState other;
  mover_step(other, c, position, heading, sensor(21));
  EXPECT_EQ(other.collisions, 0);
}

TEST_F(MoverFixture, StopCancelsRunningPrimitive) {
  mover_set_target(m, c, {1.0, 0.0}, false, position, rng);
  for (int t = 0; t < 5; ++t) tick();
  ASSERT_EQ(m.current, Primitive::kForward);
  mover_stop(m);
  EXPECT_TRUE(mover_is_idle(m));
}

}  // namespace
}  // namespace sf
