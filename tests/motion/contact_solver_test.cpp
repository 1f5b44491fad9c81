// dynamics2d contacts: bounded drive joints against velocity-level, frictional contacts.
#include "motion/contact_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "motion/physics.h"

namespace sf {
namespace {

constexpr double kR = 0.085036758;
constexpr double kSpeed = 0.16;

struct Scene {
  ContactSolver solver{ContactSolverParams{}};
  std::vector<SolverBody> bodies;

  void add(Vec2 position, Vec2 drive_velocity) {
    SolverBody b;
    b.robot = static_cast<std::uint32_t>(bodies.size());
    b.position = position;
    b.velocity = drive_velocity;  // already at its wheel speed
    b.drive_velocity = drive_velocity;
    bodies.push_back(b);
  }
  /// `ticks` ticks of 1/16 s with every pair as a candidate.
  void run(int ticks) {
    std::vector<ContactSolver::Pair> pairs;
    for (std::uint32_t i = 0; i < bodies.size(); ++i)
      for (std::uint32_t j = i + 1; j < bodies.size(); ++j) pairs.emplace_back(i, j);
    for (int t = 0; t < ticks; ++t) solver.solve(bodies, pairs);
  }
};

TEST(ContactSolver, AFreeBodyMovesAsTheTickTableSays) {
  Scene s;
  s.add({0, 0}, {kSpeed, 0});
  s.run(1);
  EXPECT_NEAR(s.bodies[0].position.x, kSpeed / 16.0, 1e-15);
  EXPECT_EQ(s.bodies[0].position.y, 0.0);
  // From rest: the first tick of a drive, as make_tick_motion_table computes it.
  MotionParams params;
  const auto table =
      make_tick_motion_table(make_mover_constants(params, 16.0, 6.915), 1.0 / 16.0, 0.14);
  Scene from_rest;
  from_rest.add({0, 0}, {kSpeed, 0});
  from_rest.bodies[0].velocity = {};
  from_rest.run(1);
  EXPECT_NEAR(from_rest.bodies[0].position.x,
              table[tick_motion_index(Primitive::kStop, Primitive::kForward)].advance_m, 1e-15);
}

TEST(ContactSolver, ADriveIntoAStandingRobotCarriesBothOnTheSharedMomentum) {
  // No ground friction in dynamics2d: the contact is inelastic (both at 0.08 m/s), then the
  // driver's joint pulls forward with 15 N and the standing robot's holds back with 15 N, so
  // the pair drifts on at half speed, touching, neither stalled nor shoved apart.
  Scene s;
  s.add({0, 0}, {kSpeed, 0});          // drives +x
  s.add({2 * kR + 0.005, 0}, {0, 0});  // stands 5 mm ahead
  s.run(32);                           // 2 s
  EXPECT_NEAR(s.bodies[0].velocity.x, 0.5 * kSpeed, 1e-3);
  EXPECT_NEAR(s.bodies[1].velocity.x, 0.5 * kSpeed, 1e-3);
  // Touching, overlapping by the one step of 1 mm that met the contact (chipmunk corrects no
  // overlap within its 0.1 m collision slop).
  EXPECT_NEAR(s.bodies[1].position.x - s.bodies[0].position.x, 2 * kR - 0.001, 1e-4);
  EXPECT_EQ(s.solver.touching(), 1u);
}

TEST(ContactSolver, HeadOnDrivesStallEachOther) {
  Scene s;
  s.add({-kR - 0.01, 0}, {kSpeed, 0});
  s.add({kR + 0.01, 0}, {-kSpeed, 0});
  s.run(32);
  EXPECT_NEAR(s.bodies[0].position.x, -kR, 2e-3);
  EXPECT_NEAR(s.bodies[1].position.x, kR, 2e-3);
}

TEST(ContactSolver, AnObliqueContactSlidesPastFrictionButAGrazingOneDoesNot) {
  // Friction 0.49 holds while the tangential pull is below 0.49 of the normal one, i.e. for
  // contacts within atan(0.49) = 26 deg of head-on; beyond, the driver slides along.
  const auto sideways_after = [](double contact_deg) {
    Scene s;
    const double a = contact_deg * 3.141592653589793 / 180.0;
    s.add({0, 0}, {kSpeed, 0});
    s.add(Vec2{std::cos(a), std::sin(a)} * (2 * kR + 0.002), {0, 0});
    s.run(16);
    return std::abs(s.bodies[0].position.y);
  };
  EXPECT_LT(sideways_after(15.0), 0.002);
  EXPECT_GT(sideways_after(45.0), 0.02);
}

TEST(ContactSolver, ImpulsesPersistAcrossTicksForTheWarmStart) {
  Scene s;
  s.add({0, 0}, {kSpeed, 0});
  s.add({2 * kR - 0.0001, 0}, {0, 0});
  s.run(3);
  EXPECT_EQ(s.solver.touching(), 1u);
  s.bodies[0].drive_velocity = {-kSpeed, 0};  // backs off: the contact opens
  s.run(3);
  EXPECT_EQ(s.solver.touching(), 0u);
}

TEST(ContactSolver, AContactDoesNotOutliveATickWithoutTheSolver) {
  // Two robots touch and part; many ticks later they meet again: the warm start must not
  // reuse the impulse of the first contact (chipmunk drops an arbiter within a few steps).
  Scene s;
  s.add({0, 0}, {kSpeed, 0});
  s.add({2 * kR - 0.0001, 0}, {0, 0});
  s.run(2);
  ASSERT_EQ(s.solver.touching(), 1u);
  s.solver.skip_tick();
  EXPECT_EQ(s.solver.touching(), 0u);
}

}  // namespace
}  // namespace sf
