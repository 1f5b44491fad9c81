// ARPC's robot side on hand-built perceptions: recording (period rho, spacing alpha, only while
// searching / on a repulsion trip), the full-memory return rule, reporting at the nest with and
// without a resource, the departure order, the repulsion leg and the spiral; then the
// authors'-code variant's differences.
#include "controllers/arpc/arpc_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "controllers/cpfa/cpfa_controller.h"
#include "sim/sim_config.h"

namespace sf {
namespace {

struct ArpcRobotFixture : ::testing::Test {
  SimConfig config;
  ArpcSettings settings;
  ArpcConstants k;
  std::vector<Vec2> food;
  UniformGrid grid;
  ArpcRobot robot;
  Perception in;
  std::unique_ptr<ArpcNest> nest;
  std::vector<std::uint32_t> radio;

  void SetUp() override {
    config.swarm.robots = 1;
    init();
    in.clock = TickClock::at(8, 16);  // a half-second tick
    set_food({});
  }
  /// Re-resolves the settings after a test changed config.
  void init() {
    const ControllerContext context = controller_context(config);
    settings = resolve_arpc_settings(context, config.params<ArpcParams>());
    k.cpfa = make_cpfa_constants(context, config.params<CpfaParams>());
    k.settings = &settings;
    CpfaRobot c;
    c.rng = Rng(42);
    robot = make_arpc_robot(c, settings);
    nest = std::make_unique<ArpcNest>(context, settings, config.params<CpfaParams>());
  }
  void set_food(std::vector<Vec2> items) {
    food = std::move(items);
    grid.rebuild(food, 0.5, {{-7, -7}, {7, 7}});
  }
  Command step() {
    Command out;
    ResourceSensor sensor(grid);
    in.resources = ResourceScan(sensor, in.position);
    const ArpcStep s{k, in, out, 0, &radio};
    arpc_step(robot, s, in.in_nest ? nest.get() : nullptr);
    in.resources = {};
    return out;
  }
  /// Feeds the command's target back as the mover's target (what the world does).
  void follow(const Command& out) {
    if (out.set_target) in.target = out.target;
  }
  void at_tick(std::int64_t tick) { in.clock = TickClock::at(tick, 16); }
  /// A cluster around `centre`: two reported points, then a map update.
  void seed_cluster(Vec2 centre) {
    const std::vector<Vec2> pts = {centre - Vec2{0.2, 0}, centre + Vec2{0.2, 0}};
    nest->report_trip(0, pts, {}, TripReport{});
    nest->post_step({80, 5.0, 16});
    ASSERT_FALSE(nest->map().clusters().empty());
  }
  std::vector<Vec2> held() const {
    const auto [a, b] = robot.memory.chronological();
    std::vector<Vec2> all(a.begin(), a.end());
    all.insert(all.end(), b.begin(), b.end());
    return all;
  }
};

TEST_F(ArpcRobotFixture, RecordsEveryRhoWhileSearchingAtLeastAlphaApart) {
  robot.cpfa.state = CpfaState::kSearching;
  in.target = {6.0, 6.0};  // far: no new search step
  std::vector<Vec2> expected;
  for (std::int64_t tick = 1; tick <= 32 * 10; ++tick) {
    at_tick(tick);
    in.position = {0.05 * static_cast<double>(tick) / 8.0, 0.0};  // 0.1 m/s along x
    step();
    if (tick % 32 == 0 && (expected.empty() || in.position.x - expected.back().x >= 0.75))
      expected.push_back(in.position);
  }
  EXPECT_EQ(held(), expected);
  ASSERT_EQ(expected.size(), 3u);  // x = 0.2, 1.0, 1.8: 0.2 m per rho, 0.8 m >= alpha apart
  EXPECT_NEAR(expected[1].x - expected[0].x, 0.8, 1e-12);
}

TEST_F(ArpcRobotFixture, DoesNotRecordWhileDepartingReturningOrSurveying) {
  for (const CpfaState state :
       {CpfaState::kDeparting, CpfaState::kReturning, CpfaState::kSurveying}) {
    robot.cpfa.state = state;
    at_tick(64);
    in.position = {2.0, 2.0};
    Command out;
    arpc_record_if_due(robot, ArpcStep{k, in, out, 0, nullptr});
    EXPECT_TRUE(robot.memory.empty());
  }
  robot.phase = ArpcPhase::kRepulsionLeg;  // the outbound leg records
  Command out;
  arpc_record_if_due(robot, ArpcStep{k, in, out, 0, nullptr});
  EXPECT_EQ(robot.memory.size(), 1u);
}

TEST_F(ArpcRobotFixture, FullMemoryRaisesTheReturnProbability) {
  Command out;
  const ArpcStep s{k, in, out, 0, nullptr};
  const double p_r = config.params<CpfaParams>().prob_return_to_nest;
  EXPECT_DOUBLE_EQ(arpc_return_probability(robot, s), p_r);
  for (int i = 0; i < 49; ++i) robot.memory.record({0.0, 1.0 * i}, 0.75);
  EXPECT_DOUBLE_EQ(arpc_return_probability(robot, s), p_r);
  robot.memory.record({5.0, 0.0}, 0.75);  // the 50th point
  EXPECT_DOUBLE_EQ(arpc_return_probability(robot, s), p_r / 0.7);
  robot.memory.record({6.0, 0.0}, 0.75);  // overwrites: still full
  EXPECT_DOUBLE_EQ(arpc_return_probability(robot, s), p_r / 0.7);
}

TEST_F(ArpcRobotFixture, FullMemoryReturnRuleSendsTheRobotHome) {
  config.params<ArpcParams>().full_memory_return_factor = 1000.0;  // p = min(1, 0.001 * 1000)
  config.params<ArpcParams>().lambda = 2;
  init();
  robot.cpfa.state = CpfaState::kSearching;
  in.position = in.target = {2.0, 2.0};  // search target reached
  step();
  EXPECT_EQ(robot.cpfa.state, CpfaState::kSearching);  // memory not full: p_r = 0.001
  robot.memory.record({0, 0}, 0.75);
  robot.memory.record({1, 0}, 0.75);
  const Command out = step();
  EXPECT_EQ(robot.cpfa.state, CpfaState::kReturning);
  EXPECT_EQ(out.target, kNestCentre);
}

TEST_F(ArpcRobotFixture, ReportsAndForgetsItsPointsAtTheNestWithAResource) {
  robot.cpfa.state = CpfaState::kReturning;
  robot.cpfa.holding_food = true;
  robot.memory.record({3, 3}, 0.75);
  robot.memory.record({4, 3}, 0.75);
  in.in_nest = true;
  const Command out = step();
  EXPECT_TRUE(out.deliver);
  EXPECT_TRUE(robot.memory.empty());
  EXPECT_EQ(std::vector<Vec2>(nest->map().pending().begin(), nest->map().pending().end()),
            (std::vector<Vec2>{{3, 3}, {4, 3}}));
  EXPECT_EQ(nest->stats().reports, 1);
  EXPECT_EQ(robot.cpfa.state, CpfaState::kDeparting);
}

TEST_F(ArpcRobotFixture, ReportsItsPointsAtTheNestWithoutAResource) {
  robot.cpfa.state = CpfaState::kReturning;
  robot.memory.record({-3, 1}, 0.75);
  in.in_nest = false;
  step();  // outside the nest: nothing is reported
  EXPECT_EQ(nest->stats().reports, 0);
  EXPECT_EQ(robot.memory.size(), 1u);
  in.in_nest = true;
  const Command out = step();
  EXPECT_FALSE(out.deliver);
  EXPECT_TRUE(robot.memory.empty());
  EXPECT_EQ(nest->map().pending().size(), 1u);
  EXPECT_EQ(nest->stats().points_reported, 1);
}

TEST_F(ArpcRobotFixture, DepartureOrderIsFidelityThenPheromoneThenRepulsion) {
  robot.cpfa.state = CpfaState::kReturning;
  in.in_nest = true;
  // Empty map: CPFA's uninformed departure (paper variant).
  Command out = step();
  EXPECT_FALSE(robot.cpfa.informed);
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
  EXPECT_NEAR(std::max(std::abs(out.target.x), std::abs(out.target.y)), settings.forage_half_m,
              1e-12);
  EXPECT_EQ(nest->stats().empty_map_fallbacks, 1);
  // With a cluster: a repulsion target outside every cluster.
  seed_cluster({1.0, 1.0});
  robot.cpfa.state = CpfaState::kReturning;
  out = step();
  EXPECT_EQ(robot.phase, ArpcPhase::kRepulsionLeg);
  EXPECT_TRUE(robot.trip.repulsion_trip);
  EXPECT_FALSE(nest->map().inside_any(out.target));
  EXPECT_FALSE(out.heading_to_nest);
  EXPECT_EQ(nest->stats().repulsion_trips, 1);
  // A pheromone comes first.
  nest->pheromones().lay({-4.0, 1.0}, 0.0);
  robot = make_arpc_robot(robot.cpfa, settings);
  robot.cpfa.state = CpfaState::kReturning;
  out = step();
  EXPECT_EQ(out.target, Vec2(-4.0, 1.0));
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
  // Site fidelity comes before the pheromone.
  config.params<CpfaParams>().rate_site_fidelity = 1e-9;  // P(k; ~0) = 1
  robot.cpfa.state = CpfaState::kReturning;
  robot.cpfa.update_fidelity = true;
  robot.cpfa.site_fidelity = {2.5, -2.0};
  out = step();
  EXPECT_EQ(out.target, Vec2(2.5, -2.0));
  EXPECT_TRUE(robot.cpfa.using_site_fidelity);
}

TEST_F(ArpcRobotFixture, AFindOnTheRepulsionLegSendsTheRobotHome) {
  robot.phase = ArpcPhase::kRepulsionLeg;
  robot.trip.repulsion_trip = true;
  in.position = {1.0, 1.0};
  in.target = {5.0, 5.0};
  set_food({{1.05, 1.0}});
  const Command out = step();
  EXPECT_EQ(out.pickup, 0);
  EXPECT_TRUE(out.stop);  // "immediately returns": the rest of the leg is dropped
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
  EXPECT_EQ(robot.cpfa.state, CpfaState::kSurveying);  // CPFA survey, then home
  EXPECT_TRUE(robot.trip.found_on_leg);
  EXPECT_EQ(out.target, kNestCentre);
}

TEST_F(ArpcRobotFixture, StopOnPickupCanBeSwitchedOff) {
  config.params<ArpcParams>().stop_on_pickup = ArpcSwitch::kOff;
  init();
  robot.phase = ArpcPhase::kRepulsionLeg;
  in.position = {1.0, 1.0};
  in.target = {5.0, 5.0};
  set_food({{1.05, 1.0}});
  const Command out = step();
  EXPECT_EQ(out.pickup, 0);
  EXPECT_FALSE(out.stop);  // the running drive goes on; the nest target waits for it
  EXPECT_EQ(out.target, kNestCentre);
}

TEST_F(ArpcRobotFixture, CountsDeparturesByKind) {
  robot.cpfa.state = CpfaState::kReturning;
  in.in_nest = true;
  step();  // empty map: uninformed
  EXPECT_EQ(robot.cpfa.counters.random_trips, 1);
  seed_cluster({1.0, 1.0});
  robot.cpfa.state = CpfaState::kReturning;
  step();
  EXPECT_EQ(robot.counters.repulsion_trips, 1);
  nest->pheromones().lay({-4.0, 1.0}, 0.0);
  robot.cpfa.state = CpfaState::kReturning;
  robot.phase = ArpcPhase::kCpfa;
  step();
  EXPECT_EQ(robot.cpfa.counters.pheromone_trips, 1);
  EXPECT_EQ(robot.cpfa.counters.random_trips, 1);
  EXPECT_EQ(robot.counters.repulsion_trips, 1);
  EXPECT_EQ(robot.cpfa.counters.site_fidelity_trips, 0);
}

TEST_F(ArpcRobotFixture, LostFlagDoesNotSurviveTheNestInThePaperVariant) {
  EXPECT_FALSE(settings.lost_persists);
  robot.lost = true;
  robot.cpfa.state = CpfaState::kReturning;
  in.in_nest = true;
  step();
  EXPECT_FALSE(robot.lost);
  EXPECT_FALSE(robot.wall_targets);
  EXPECT_EQ(robot.counters.lost_trips, 0);
}

TEST_F(ArpcRobotFixture, ArrivalStartsASquareSpiralOfRadiusTauThenRandomSearch) {
  robot.phase = ArpcPhase::kRepulsionLeg;
  robot.trip.repulsion_trip = true;
  in.position = {3.0, -2.0};
  in.target = {3.02, -2.0};  // within 0.05 m: arrived
  at_tick(9);                // arrival is checked on any tick
  Command out = step();
  ASSERT_EQ(robot.phase, ArpcPhase::kSpiral);
  ASSERT_TRUE(out.set_target);
  EXPECT_NEAR(out.target.x, 3.0, 1e-12);
  EXPECT_NEAR(out.target.y, -2.0 + config.params<ArpcParams>().spiral_gap_m,
              1e-12);  // first leg: north
  follow(out);
  int waypoints = 0;
  for (std::int64_t tick = 16; robot.phase == ArpcPhase::kSpiral && waypoints < 1000; tick += 8) {
    at_tick(tick);
    in.position = in.target;  // the robot reached its waypoint
    const Vec2 reached = in.position;
    out = step();
    follow(out);
    ++waypoints;
    EXPECT_LE(std::max(std::abs(reached.x - 3.0), std::abs(reached.y + 2.0)),
              settings.tau_m + 1e-9);
  }
  EXPECT_GT(waypoints, 8);  // radius 0.98 m at 0.26 m gaps: a few circuits
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
  EXPECT_EQ(robot.cpfa.state, CpfaState::kSearching);
  EXPECT_FALSE(robot.cpfa.informed);  // CPFA's random search from here
  EXPECT_TRUE(robot.trip.spiral_exhausted);
  EXPECT_EQ(radio, (std::vector<std::uint32_t>{0}));
  EXPECT_NEAR(distance(out.target, in.position), config.params<CpfaParams>().search_step_m, 1e-12);
}

TEST_F(ArpcRobotFixture, SpiralScansForResources) {
  robot.phase = ArpcPhase::kRepulsionLeg;
  robot.trip.repulsion_trip = true;
  in.position = in.target = {0.0, 3.0};
  follow(step());
  ASSERT_EQ(robot.phase, ArpcPhase::kSpiral);
  set_food({{0.1, 3.3}});
  in.position = {0.05, 3.3};
  at_tick(16);
  const Command out = step();
  EXPECT_EQ(out.pickup, 0);
  EXPECT_TRUE(robot.trip.found_in_spiral);
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
}

struct AuthorsRobotFixture : ArpcRobotFixture {
  void SetUp() override {
    config.params<ArpcParams>().variant = ArpcVariant::kAuthorsCode;
    ArpcRobotFixture::SetUp();
  }
};

TEST_F(AuthorsRobotFixture, StartsSearchingTowardsAWallPoint) {
  EXPECT_EQ(robot.cpfa.state, CpfaState::kSearching);
  at_tick(1);
  in.position = {1.0, 0.5};
  const Command out = step();
  ASSERT_TRUE(out.set_target);
  EXPECT_NEAR(std::max(std::abs(out.target.x), std::abs(out.target.y)), settings.forage_half_m,
              1e-12);
  EXPECT_EQ(robot.cpfa.state, CpfaState::kSearching);
  EXPECT_FALSE(robot.start_pending);
}

TEST_F(AuthorsRobotFixture, SkipsTheSurveyAfterAPickup) {
  robot.start_pending = false;
  in.position = {1.0, 1.0};
  in.target = {4.0, 4.0};
  set_food({{1.05, 1.0}});
  step();
  EXPECT_EQ(robot.cpfa.state, CpfaState::kReturning);
}

TEST_F(AuthorsRobotFixture, SpiralStartsAfterSixInformedStepsAndEndsWithWallTargets) {
  robot.start_pending = false;
  config.params<CpfaParams>().prob_return_to_nest = 0.0;  // no give-up at the ~330 spiral waypoints
  robot.phase = ArpcPhase::kRepulsionLeg;
  robot.trip.repulsion_trip = true;
  for (int i = 0; i < 4; ++i) robot.memory.record({-6.0 + 2.0 * i, 6.5}, 0.75);
  in.position = in.target = {2.0, 2.0};
  step();
  EXPECT_EQ(robot.phase, ArpcPhase::kCpfa);
  EXPECT_TRUE(robot.awaiting_spiral);
  EXPECT_TRUE(robot.cpfa.informed);
  int informed_steps = 0;
  std::int64_t tick = 16;
  for (; robot.phase == ArpcPhase::kCpfa && informed_steps < 20; tick += 8) {
    at_tick(tick);
    in.position = in.target;
    const Command out = step();
    if (robot.phase == ArpcPhase::kCpfa) informed_steps += out.set_target;
    follow(out);
  }
  EXPECT_EQ(informed_steps, 6);
  ASSERT_EQ(robot.phase, ArpcPhase::kSpiral);
  EXPECT_TRUE(robot.spiral.archimedean);
  EXPECT_EQ(robot.spiral.arch.centre, Vec2(2.0, 2.0));  // the arrival point
  for (int n = 0; robot.phase == ArpcPhase::kSpiral && n < 2000; ++n, tick += 8) {
    at_tick(tick);
    in.position = in.target;
    follow(step());
  }
  EXPECT_EQ(robot.spiral.arch.index, 327);  // 0.01 * 0.3 * 327 > 0.98 >= 0.01 * 0.3 * 326
  EXPECT_TRUE(robot.trip.spiral_exhausted);
  EXPECT_TRUE(robot.wall_targets);
  EXPECT_TRUE(robot.lost);
  EXPECT_EQ(robot.counters.lost_resource_events, 1);
  EXPECT_NEAR(std::max(std::abs(in.target.x), std::abs(in.target.y)), settings.forage_half_m,
              1e-12);
  EXPECT_EQ(radio, (std::vector<std::uint32_t>{0}));
}

TEST_F(AuthorsRobotFixture, FruitlessInformedTripsSpiralWithTheLostGrowthForGood) {
  robot.start_pending = false;
  robot.cpfa.state = CpfaState::kSearching;
  robot.cpfa.informed = true;  // a site-fidelity trip that arrived
  config.params<CpfaParams>().prob_return_to_nest = 0.0;
  in.position = in.target = {-1.0, 3.0};
  for (std::int64_t tick = 8; robot.phase == ArpcPhase::kCpfa && tick < 400; tick += 8) {
    at_tick(tick);
    in.position = in.target;
    follow(step());
  }
  ASSERT_EQ(robot.phase, ArpcPhase::kSpiral);
  EXPECT_FALSE(robot.mission_spiral);
  EXPECT_TRUE(robot.trip.lost_spiral);
  EXPECT_TRUE(robot.lost);  // set by the lost-resource rule
  EXPECT_EQ(robot.counters.lost_resource_events, 1);
  EXPECT_EQ(robot.spiral.arch.growth_m_per_rad, 0.05);
  EXPECT_EQ(robot.spiral_growth_m_per_rad, 0.05);  // later mission spirals use it too
}

TEST_F(AuthorsRobotFixture, PickupStopsTheRobotInEveryPhase) {
  robot.start_pending = false;
  set_food({{1.05, 1.0}});
  in.position = {1.0, 1.0};
  in.target = {5.0, 5.0};
  for (const ArpcPhase phase : {ArpcPhase::kCpfa, ArpcPhase::kRepulsionLeg, ArpcPhase::kSpiral}) {
    robot.phase = phase;
    robot.cpfa.state = CpfaState::kSearching;
    robot.cpfa.holding_food = false;
    const Command out = step();
    EXPECT_EQ(out.pickup, 0);
    EXPECT_TRUE(out.stop);
    EXPECT_EQ(out.target, kNestCentre);
    EXPECT_EQ(robot.cpfa.state, CpfaState::kReturning);
  }
}

/// Wall points within 2 alpha of the trip's points everywhere: no "unvisited" draw succeeds.
void cover_the_walls(RepulsiveMemory& memory, double h) {
  for (double t = -h; t <= h; t += 1.0) {
    for (const Vec2 p : {Vec2{t, h}, Vec2{t, -h}, Vec2{h, t}, Vec2{-h, t}}) memory.record(p, 0.75);
  }
}

TEST_F(AuthorsRobotFixture, AnExhaustedSpiralTakesOnePlainWallPointThenUnvisitedOnes) {
  config.params<CpfaParams>().prob_return_to_nest = 0.0;
  init();
  robot.start_pending = false;
  cover_the_walls(robot.memory, settings.forage_half_m);
  robot.phase = ArpcPhase::kSpiral;
  robot.mission_spiral = true;
  robot.spiral.archimedean = true;
  robot.spiral.arch = ArchimedeanSpiral{{2.0, 2.0}, 0.3, 0.01, settings.tau_m, 326};  // last
  in.position = in.target = robot.spiral.waypoint();
  at_tick(16);  // a decision tick, not a recording tick
  CpfaRobot replay = robot.cpfa;
  Command plain;
  replay.rng.uniform01();  // the spiral's p_r draw
  cpfa_random_departure(replay, CpfaStep{k.cpfa, in, plain});
  Command out = step();
  ASSERT_EQ(robot.phase, ArpcPhase::kCpfa);
  EXPECT_TRUE(robot.wall_targets);
  EXPECT_EQ(out.target, plain.target);  // one draw, although it lies near the trip's points
  // The next reached target: up to 50 draws for a point >= 2 alpha from the trip's points;
  // none is free here, so the 50th is taken.
  in.position = in.target = out.target;
  at_tick(24);
  replay = robot.cpfa;
  replay.rng.uniform01();  // p_r
  Command unvisited;
  for (int i = 0; i < 50; ++i) cpfa_random_departure(replay, CpfaStep{k.cpfa, in, unvisited});
  out = step();
  EXPECT_EQ(out.target, unvisited.target);
}

/// A robot home with a resource and a remembered site that site fidelity will choose.
struct AuthorsLostFixture : AuthorsRobotFixture {
  const Vec2 site{2.5, -2.0};
  void SetUp() override {
    AuthorsRobotFixture::SetUp();
    config.params<CpfaParams>().rate_site_fidelity =
        1e-9;  // P(k; ~0) = 1: site fidelity at every return
    config.params<CpfaParams>().prob_return_to_nest = 0.0;
    init();
    robot.start_pending = false;
  }
  void come_home_with_food() {
    robot.phase = ArpcPhase::kCpfa;
    robot.cpfa.state = CpfaState::kReturning;
    robot.cpfa.holding_food = true;
    robot.cpfa.update_fidelity = true;
    robot.cpfa.site_fidelity = site;
    robot.cpfa.resource_density = 1;
    in.in_nest = true;
    in.position = {0.1, 0.0};
  }
  /// Drives the departure to the site and takes the first search decision there.
  Command arrive_and_search() {
    in.in_nest = false;
    in.position = in.target = site;
    at_tick(32 * 10 + 8);
    step();  // DEPARTING: arrived, SEARCHING
    EXPECT_EQ(robot.cpfa.state, CpfaState::kSearching);
    at_tick(32 * 10 + 16);
    return step();
  }
};

TEST_F(AuthorsLostFixture, LostFlagSurvivesADelivery) {
  robot.lost = true;
  come_home_with_food();
  const Command out = step();
  EXPECT_TRUE(out.deliver);
  EXPECT_EQ(out.target, site);
  EXPECT_EQ(robot.cpfa.counters.site_fidelity_trips, 1);
  EXPECT_TRUE(robot.lost);
  EXPECT_TRUE(robot.wall_targets);
  EXPECT_EQ(robot.counters.lost_trips, 1);
}

TEST_F(AuthorsLostFixture, LostFlagTakesPrecedenceOverInformedSearch) {
  robot.lost = true;
  come_home_with_food();
  step();
  ASSERT_TRUE(robot.cpfa.informed);
  const Command out = arrive_and_search();
  ASSERT_TRUE(out.set_target);
  EXPECT_NEAR(std::max(std::abs(out.target.x), std::abs(out.target.y)), settings.forage_half_m,
              1e-12);  // a wall target, not an informed step
  EXPECT_FALSE(robot.cpfa.informed);
  EXPECT_EQ(robot.cpfa.search_time, 0);
}

TEST_F(AuthorsLostFixture, WithoutTheFlagTheSameTripSearchesInformed) {
  come_home_with_food();
  step();
  EXPECT_FALSE(robot.wall_targets);
  const Command out = arrive_and_search();
  ASSERT_TRUE(out.set_target);
  EXPECT_NEAR(distance(out.target, site), config.params<CpfaParams>().search_step_m, 1e-12);
  EXPECT_TRUE(robot.cpfa.informed);
  EXPECT_EQ(robot.cpfa.search_time, 1);
}

TEST_F(AuthorsLostFixture, ASweepTripScansOnceAtTheSiteFirst) {
  robot.lost = true;
  come_home_with_food();
  step();
  set_food({site + Vec2{0.05, 0.0}});
  const Command out = arrive_and_search();
  EXPECT_EQ(out.pickup, 0);
  EXPECT_EQ(out.target, kNestCentre);
}

TEST_F(AuthorsLostFixture, LostFlagIsClearedByAGiveUp) {
  config.params<CpfaParams>().prob_return_to_nest = 1.0;
  init();
  robot.start_pending = false;
  robot.lost = true;
  robot.wall_targets = true;
  robot.cpfa.state = CpfaState::kSearching;
  in.position = in.target = {3.0, 3.0};
  step();
  EXPECT_EQ(robot.cpfa.state, CpfaState::kReturning);
  EXPECT_FALSE(robot.lost);
  EXPECT_EQ(robot.cpfa.counters.give_ups, 1);
  in.in_nest = true;
  in.position = {0.1, 0.0};
  step();
  EXPECT_FALSE(robot.wall_targets);  // the next trip searches as CPFA does
  EXPECT_EQ(robot.counters.lost_trips, 0);
}

TEST_F(AuthorsLostFixture, LostFlagIsClearedByARepulsionTripButNotByARandomOne) {
  robot.lost = true;
  robot.cpfa.state = CpfaState::kReturning;
  in.in_nest = true;
  in.position = {0.1, 0.0};
  at_tick(0);  // repulsion chosen with probability t / 120 s = 0: a random trip
  step();
  EXPECT_EQ(robot.cpfa.counters.random_trips, 1);
  EXPECT_TRUE(robot.lost);
  EXPECT_TRUE(robot.wall_targets);
  robot.cpfa.state = CpfaState::kReturning;
  at_tick(16 * 200);  // t >= 120 s: always a repulsion target (the empty map is free)
  step();
  EXPECT_EQ(robot.phase, ArpcPhase::kRepulsionLeg);
  EXPECT_EQ(robot.counters.repulsion_trips, 1);
  EXPECT_FALSE(robot.lost);
  EXPECT_FALSE(robot.wall_targets);
  EXPECT_EQ(robot.counters.lost_trips, 1);
}

}  // namespace
}  // namespace sf
