#include "motion/physics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/angle.h"
#include "core/rng.h"

namespace sf {
namespace {

constexpr double kR = 0.085;

NeighbourList index_of(const std::vector<Vec2>& p) {
  UniformGrid g;
  g.rebuild(p, 0.32, {{-7, -7}, {7, 7}});
  NeighbourList near;
  near.build(p, g, 0.32);
  return near;
}

TEST(Physics, PrimitivesDriveStraightAndTurnOnTheSpot) {
  MotionParams params;
  params.drive_model = DriveModel::kIdeal;
  const MoverConstants c = make_mover_constants(params, 16.0, 6.915);
  const auto motions = make_tick_motion_table(c, 1.0, 0.14);
  std::vector<Vec2> p = {{0, 0}, {0, 0}, {1, 1}};
  std::vector<double> h = {0.0, 0.0, 0.5};
  std::vector<Vec2> dir = {{1, 0}, {1, 0}, Vec2::from_polar(1.0, 0.5)};
  std::vector<MoverState> m(3);
  m[0].wheels = Primitive::kForward;
  m[1].wheels = Primitive::kTurnLeft;
  m[2].wheels = Primitive::kStop;
  std::vector<Primitive> applied(3, Primitive::kStop);
  integrate_primitives(p, h, dir, m, applied, motions);
  EXPECT_EQ(applied[0], Primitive::kForward);
  EXPECT_DOUBLE_EQ(p[0].x, params.forward_speed_mps);  // 1 s at the forward speed
  EXPECT_EQ(p[0].y, 0.0);
  EXPECT_EQ(h[0], 0.0);
  EXPECT_NEAR(h[1], 2.0 * params.rotation_speed_mps / 0.14, 1e-12);  // omega = (r - l) / b
  EXPECT_NEAR(dir[1].angle(), h[1], 1e-12);
  EXPECT_EQ(p[1], Vec2(0, 0));  // turns on the spot
  EXPECT_EQ(p[2], Vec2(1, 1));  // stopped: nothing moves, bit for bit
  EXPECT_EQ(h[2], 0.5);
  EXPECT_EQ(dir[2], Vec2::from_polar(1.0, 0.5));
  EXPECT_THROW(tick_motion({0.1, 0.2}, 1.0, 0.14), std::invalid_argument);
}

TEST(Physics, Dynamics2dMovesTheFirstStepOfATickWithTheLastTicksVelocity) {
  MotionParams params;  // dynamics2d: 10 steps, 15 N on 1.68 kg
  const MoverConstants c = make_mover_constants(params, 16.0, 6.915);
  const auto table = make_tick_motion_table(c, 1.0 / 16.0, 0.14);
  const double omega_tick = 0.16 / 0.14 / 16.0;  // a whole tick's turn at 1.1429 rad/s
  const auto motion = [&](Primitive last, Primitive now) {
    return table[tick_motion_index(last, now)];
  };
  // A turn starts one step late and ends one step late: 0.9 and 0.1 of a tick.
  EXPECT_NEAR(motion(Primitive::kStop, Primitive::kTurnLeft).heading_step_rad, 0.9 * omega_tick,
              1e-15);
  EXPECT_NEAR(motion(Primitive::kTurnLeft, Primitive::kTurnLeft).heading_step_rad, omega_tick,
              1e-15);
  EXPECT_NEAR(motion(Primitive::kTurnLeft, Primitive::kStop).heading_step_rad, 0.1 * omega_tick,
              1e-15);
  EXPECT_NEAR(motion(Primitive::kTurnRight, Primitive::kTurnLeft).heading_step_rad,
              0.8 * omega_tick, 1e-15);
  // A drive accelerates at 15 N / 1.68 kg over its first steps and brakes as long: the tick
  // it starts covers 8.05 mm, a full one 10 mm, the one after 1.95 mm; the total is the ideal.
  const double start = motion(Primitive::kStop, Primitive::kForward).advance_m;
  const double full = motion(Primitive::kForward, Primitive::kForward).advance_m;
  const double stop = motion(Primitive::kForward, Primitive::kStop).advance_m;
  EXPECT_NEAR(start, 0.008046, 1e-6);
  EXPECT_DOUBLE_EQ(full, 0.01);
  EXPECT_NEAR(start + stop, 0.01, 1e-15);
  EXPECT_EQ(motion(Primitive::kStop, Primitive::kStop).advance_m, 0.0);
  // A force too small to reach the wheel speed within a tick is refused.
  params.drive_max_force_n = 0.5;
  EXPECT_THROW(make_tick_motion_table(make_mover_constants(params, 16.0, 6.915), 1.0 / 16.0, 0.14),
               std::invalid_argument);
}

TEST(Physics, TheDriveModelCheckRefusesTickRatesTheTableCannotModel) {
  // 15 N on 1.68 kg reaches 0.16 m/s in 0.0179 s: a tick may not be shorter (the table assumes
  // a drive settles within its tick), so 54 tps is the most, and the ideal drive has no limit.
  MotionParams p;
  EXPECT_FALSE(drive_model_problem(p, 16));
  EXPECT_FALSE(drive_model_problem(p, 54));
  const auto problem = drive_model_problem(p, 56);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("'motion.drive_max_force_n' / 'run.ticks_per_second'"),
            std::string::npos);
  EXPECT_NE(problem->find("at most 54 ticks per second"), std::string::npos);
  p.drive_max_force_n = 60.0;
  EXPECT_FALSE(drive_model_problem(p, 56));
  p.drive_model = DriveModel::kIdeal;
  EXPECT_FALSE(drive_model_problem(p, 1000));
}

TEST(Physics, ContactsSeparateOverlappingRobotsAndKeepThemInside) {
  Rng rng(3);
  std::vector<Vec2> p;
  for (int i = 0; i < 300; ++i) p.push_back({rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)});
  p.push_back({7.5, 0.0});  // outside the arena
  for (int round = 0; round < 40; ++round) {
    auto g = index_of(p);
    resolve_contacts(p, kR, 7.0, g, 4);
  }
  double worst = 1.0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(std::abs(p[i].x), 7.0 - kR + 1e-12);
    for (size_t j = i + 1; j < p.size(); ++j) worst = std::min(worst, distance(p[i], p[j]));
  }
  EXPECT_GT(worst, 2 * kR - 1e-3);
}

TEST(Physics, NeighbourListMatchesBruteForce) {
  Rng rng(11);
  std::vector<Vec2> p;
  for (int i = 0; i < 400; ++i) p.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3)});
  const NeighbourList near = index_of(p);
  size_t expected = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) expected += distance_sq(p[i], p[j]) <= 0.32 * 0.32;
  EXPECT_EQ(near.pairs().size(), expected);
  for (const auto& [i, j] : near.pairs()) {
    EXPECT_LT(i, j);
    EXPECT_LE(distance(p[i], p[j]), 0.32);
  }
  size_t degree_sum = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) degree_sum += near.of(i).size();
  EXPECT_EQ(degree_sum, 2 * expected);
}

TEST(Physics, SweepNeighboursEqualGridNeighbours) {
  Rng rng(12);
  std::vector<Vec2> p;
  for (int i = 0; i < 30; ++i) p.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
  const NeighbourList grid_list = index_of(p);
  NeighbourList sweep;
  for (int round = 0; round < 3; ++round) {  // the x order persists between builds
    sweep.build_sweep(p, 0.32);
    ASSERT_EQ(sweep.pairs().size(), grid_list.pairs().size());
    for (size_t k = 0; k < sweep.pairs().size(); ++k)
      EXPECT_EQ(sweep.pairs()[k], grid_list.pairs()[k]);
  }
}

TEST(Physics, ReachListsHoldExactlyTheRobotsWithinReachAscending) {
  Rng rng(15);
  for (const double spread : {3.0, 0.6}) {  // sparse, then a pile-up past the capacity
    std::vector<Vec2> p;
    for (int i = 0; i < 120; ++i)
      p.push_back({rng.uniform(-spread, spread), rng.uniform(-spread, spread)});
    UniformGrid g;
    g.rebuild(p, 0.52, {{-7, -7}, {7, 7}});
    NeighbourList wider;
    wider.build(p, g, 0.52);
    ReachLists reach;
    const double reach_sq = 0.27 * 0.27;
    const double contact_sq = 0.17 * 0.17;
    const std::uint32_t touching = reach.build(wider, p, reach_sq, contact_sq);
    std::uint32_t expected_touching = 0;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j)
        expected_touching += distance_sq(p[i], p[j]) < contact_sq;
    EXPECT_EQ(touching, expected_touching);
    bool overflowed = false;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      std::vector<std::uint32_t> expected, got;
      for (std::uint32_t j = 0; j < p.size(); ++j)
        if (j != i && distance_sq(p[i], p[j]) <= reach_sq) expected.push_back(j);
      for (const std::uint32_t j : reach.of(i, wider))
        if (distance_sq(p[i], p[j]) <= reach_sq) got.push_back(j);  // past capacity: wider list
      overflowed |= reach.of(i, wider).size() > ReachLists::kCapacity;
      EXPECT_EQ(got, expected) << i;
      EXPECT_EQ(reach.any(i), !expected.empty()) << i;
      EXPECT_TRUE(std::is_sorted(reach.of(i, wider).begin(), reach.of(i, wider).end()));
    }
    if (spread < 1.0) {
      EXPECT_TRUE(overflowed);
    }
  }
}

/// Reference: all 24 rays against every other robot, no windowing.
Vec2 brute_force_proximity(size_t robot, const std::vector<Vec2>& p, double heading) {
  double readings[24] = {};
  for (size_t j = 0; j < p.size(); ++j) {
    if (j == robot) continue;
    for (int k = 0; k < 24; ++k) {
      const double a = heading + deg_to_rad(7.5 + 15.0 * k);
      const Vec2 u = Vec2::from_polar(1.0, a);
      // March along the ray in 10 um steps: slow but obviously right. A sensor that starts
      // inside the body does not see it (chipmunk's segment query).
      if (distance(p[robot] + u * kR, p[j]) < kR) continue;
      for (double t = 0.0; t <= 0.1; t += 1e-5)
        if (distance(p[robot] + u * (kR + t), p[j]) <= kR) {
          readings[k] = std::max(readings[k], proximity_reading(t));
          break;
        }
    }
  }
  Vec2 sum;
  for (int k = 0; k < 24; ++k) sum += Vec2::from_polar(readings[k], deg_to_rad(7.5 + 15.0 * k));
  return sum / 24.0;
}

TEST(Physics, WindowedProximityEqualsAllRays) {
  Rng rng(13);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Vec2> p = {{0, 0}};
    for (int n = 0; n < 3; ++n) {
      const double d = rng.uniform(1.6 * kR, 2 * kR + 0.1);  // some overlapping bodies too
      p.push_back(Vec2::from_polar(d, rng.uniform(-kPi, kPi)));
    }
    const double heading = rng.uniform(-kPi, kPi);
    const auto near = index_of(p);
    std::vector<Vec2> dirs(p.size(), Vec2{1.0, 0.0});
    dirs[0] = Vec2::from_polar(1.0, heading);
    const Vec2 fast = ProximityRing(kR, 0.1).collision_vector(0, p, dirs, near.of(0));
    const Vec2 slow = brute_force_proximity(0, p, heading);  // robot frame, like `fast`
    EXPECT_NEAR(fast.x, slow.x, 2e-3) << trial;
    EXPECT_NEAR(fast.y, slow.y, 2e-3) << trial;
  }
}

/// Reference: all 24 rays against every other robot's body (radius kR) and gripper (radius
/// `nose`, centred kR ahead of the body), each by the law of cosines: the ray from the centre
/// at angle a meets a disc at centre C, radius r at the roots of s^2 - 2 s (C.u) + |C|^2 - r^2.
/// A disc is hit at its entry s_in if the sensor (at s = kR) is outside it and s_in - kR is
/// within range; a sensor inside a disc gets no hit from it, or reading 1 if `saturated`.
Vec2 all_rays_proximity(size_t robot, const std::vector<Vec2>& p, const std::vector<Vec2>& dirs,
                        double range, double nose = 0.0, bool saturated = false) {
  double readings[24] = {};
  const double heading = dirs[robot].angle();
  const auto cast = [&](Vec2 c, double r, int k) {
    const Vec2 u = Vec2::from_polar(1.0, heading + deg_to_rad(7.5 + 15.0 * k));
    const double along = c.dot(u), disc = along * along - c.norm_sq() + r * r;
    if (disc < 0.0) return;
    const double s_in = along - std::sqrt(disc), s_out = along + std::sqrt(disc);
    if (s_out < kR) return;  // the disc lies behind the sensor
    if (s_in < kR) {         // the sensor is inside it
      if (saturated) readings[k] = 1.0;
      return;
    }
    const double t = s_in - kR;
    if (t <= range) readings[k] = std::max(readings[k], proximity_reading(t));
  };
  for (size_t j = 0; j < p.size(); ++j) {
    if (j == robot) continue;
    for (int k = 0; k < 24; ++k) {
      cast(p[j] - p[robot], kR, k);
      if (nose > 0.0) cast(p[j] + dirs[j] * kR - p[robot], nose, k);
    }
  }
  Vec2 sum;
  for (int k = 0; k < 24; ++k) sum += Vec2::from_polar(readings[k], deg_to_rad(7.5 + 15.0 * k));
  return sum / 24.0;
}

TEST(Physics, WindowedProximityEqualsExactAllRaysEverywhere) {
  // Dense sampling of distance (every window bucket, both sides of each edge, overlapping
  // bodies too) and bearing (sensor directions, their midpoints and window edges), two ranges,
  // with and without the other robot's gripper, both readings of a sensor inside a body.
  Rng rng(14);
  struct Case {
    double range, nose;
    InsideBody inside;
  };
  for (const Case cs :
       {Case{0.1, 0.0, InsideBody::kNothing}, Case{0.05, 0.0, InsideBody::kNothing},
        Case{0.1, 0.01, InsideBody::kNothing}, Case{0.1, 0.01, InsideBody::kSaturated}}) {
    const double range = cs.range;
    const ProximityRing ring(kR, range, cs.nose, cs.inside);
    for (int trial = 0; trial < 20000; ++trial) {
      // A quarter overlapping (down to coincident centres), the rest within and past reach.
      const double d =
          rng.below(4) == 0 ? rng.uniform(0.0, 2 * kR) : rng.uniform(2 * kR, 2 * kR + range + 0.01);
      const double bearing = rng.uniform(-kPi, kPi);
      const double heading =
          rng.below(4) == 0 ? deg_to_rad(15.0 * rng.below(24)) : rng.uniform(-kPi, kPi);
      const std::vector<Vec2> p = {{0.3, -0.2}, Vec2{0.3, -0.2} + Vec2::from_polar(d, bearing)};
      const std::vector<Vec2> dirs = {Vec2::from_polar(1.0, heading),
                                      Vec2::from_polar(1.0, rng.uniform(-kPi, kPi))};
      const auto near = index_of(p);
      const Vec2 fast = ring.collision_vector(0, p, dirs, near.of(0));
      const Vec2 exact =
          all_rays_proximity(0, p, dirs, range, cs.nose, cs.inside == InsideBody::kSaturated);
      ASSERT_NEAR(fast.x, exact.x, 1e-9)
          << "d=" << d << " bearing=" << bearing << " heading=" << heading << " nose=" << cs.nose;
      ASSERT_NEAR(fast.y, exact.y, 1e-9)
          << "d=" << d << " bearing=" << bearing << " heading=" << heading;
    }
  }
}

TEST(Physics, ProximityReadingMatchesFootBotModel) {
  EXPECT_DOUBLE_EQ(proximity_reading(0.005), 1.0);
  EXPECT_NEAR(proximity_reading(0.1), 0.0100527 / 0.100163144, 1e-12);
}

TEST(Physics, AGripperFacingUsIsSeenACentimetreEarlier) {
  // Another robot along sensor 0 (7.5 deg), 0.105 m from our edge: out of range for its body,
  // but its gripper (a 1 cm disc on its front edge) faces us and is 0.095 m away.
  const Vec2 along = Vec2::from_polar(1.0, deg_to_rad(7.5));
  const std::vector<Vec2> p = {{0, 0}, along * (2 * kR + 0.105)};
  const std::vector<Vec2> facing = {{1, 0}, along * -1.0}, away = {{1, 0}, along};
  const std::vector<std::uint32_t> other = {1};
  const ProximityRing ring(kR, 0.1, 0.01);
  EXPECT_GT(ring.collision_vector(0, p, facing, other).x, 0.0);
  EXPECT_EQ(ring.collision_vector(0, p, away, other).norm(), 0.0);
  EXPECT_EQ(ProximityRing(kR, 0.1).collision_vector(0, p, facing, other).norm(), 0.0);
}

TEST(Physics, ASensorInsideAnotherBodyDoesNotSeeIt) {
  // Bodies overlapping by 3 mm, the other along sensor 0 (7.5 deg): sensor 0 starts inside
  // it and reads nothing (ARGoS), or 1 (saturated); its neighbours, 15 deg off, are outside.
  const double bearing = deg_to_rad(7.5);
  const std::vector<Vec2> p = {{0, 0}, Vec2::from_polar(2 * kR - 0.003, bearing)};
  const std::vector<Vec2> dirs = {{1, 0}, Vec2::from_polar(1.0, bearing)};
  const std::vector<std::uint32_t> other = {1};
  const Vec2 nothing = ProximityRing(kR, 0.1).collision_vector(0, p, dirs, other);
  const Vec2 saturated =
      ProximityRing(kR, 0.1, 0.0, InsideBody::kSaturated).collision_vector(0, p, dirs, other);
  EXPECT_NEAR((saturated - nothing).norm(), 1.0 / 24.0, 1e-12);  // sensor 0's reading of 1
}

TEST(Physics, ProximityVectorPointsAtTheObstacle) {
  // Obstacle 0.05 m ahead of the front edge, robot heading +90 degrees.
  std::vector<Vec2> p = {{0, 0}, {0, 2 * kR + 0.05}};
  const std::vector<Vec2> dirs = {Vec2{0, 1}, Vec2{0, 1}};
  auto g = index_of(p);
  const Vec2 v = ProximityRing(kR, 0.1).collision_vector(0, p, dirs, g.of(0));
  ASSERT_GT(v.norm(), 0.0);
  EXPECT_NEAR(v.angle(), 0.0, deg_to_rad(1.0));  // straight ahead in the robot frame
  // Out of range: nothing.
  p[1] = {0, 2 * kR + 0.15};
  g = index_of(p);
  EXPECT_EQ(ProximityRing(kR, 0.1).collision_vector(0, p, dirs, g.of(0)).norm(), 0.0);
  // Behind: vector points backwards.
  p[1] = {0, -(2 * kR + 0.03)};
  g = index_of(p);
  EXPECT_GT(std::abs(ProximityRing(kR, 0.1).collision_vector(0, p, dirs, g.of(0)).angle()),
            deg_to_rad(150));
}

}  // namespace
}  // namespace sf
