#include "sim/world_state.h"

#include <algorithm>
#include <cmath>

#include "core/angle.h"
#include "motion/physics.h"
#include "world/failures.h"
#include "world/resource_layout.h"
#include "world/start_placement.h"
#include "world/world_params.h"

namespace sf {

namespace {

/// Pickup-to-delivery time of every delivered resource, in delivery order.
std::vector<double> carry_durations_s(const std::vector<ResourceEvent>& events) {
  std::vector<double> picked_at_s;
  std::vector<double> durations;
  for (const auto& e : events) {
    const auto id = static_cast<std::size_t>(e.resource);
    if (picked_at_s.size() <= id) picked_at_s.resize(id + 1, 0.0);
    if (e.kind == EventKind::kPickup)
      picked_at_s[id] = e.time_s;
    else
      durations.push_back(e.time_s - picked_at_s[id]);
  }
  return durations;
}

/// The first pickup time of each resource picked up, in time order.
std::vector<double> first_pickup_times_s(const std::vector<ResourceEvent>& events) {
  std::vector<std::uint8_t> seen;
  std::vector<double> times;
  for (const auto& e : events) {
    if (e.kind != EventKind::kPickup) continue;
    const auto id = static_cast<std::size_t>(e.resource);
    if (seen.size() <= id) seen.resize(id + 1, 0);
    if (!seen[id]) times.push_back(e.time_s);
    seen[id] = 1;
  }
  return times;
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

ContactSolverParams contact_solver_params(const SimConfig& config) {
  const MotionParams& m = config.motion;
  ContactSolverParams p;
  p.steps = static_cast<int>(m.physics_substeps);
  p.iterations = static_cast<int>(m.physics_substeps);  // ARGoS: one attribute for both
  p.step_s = config.run.dt_s() / static_cast<double>(m.physics_substeps);
  p.mass_kg = m.robot_mass_kg;
  p.max_drive_impulse_ns = m.drive_max_force_n * p.step_s;
  p.friction = m.robot_friction;
  p.radius_m = kRobotRadius_m;
  return p;
}

double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// The neighbour list is checked (and rebuilt if stale) before contacts push robots apart;
// its radius is widened by this margin (more than any push in one tick) and users test
// exact distances.
constexpr double kIndexMargin_m = 0.05;
// Verlet skin: the list is built this much wider and kept until some robot has moved half
// of it (a robot drives 0.01 m per tick at 16 tps, so it lasts several ticks). Users filter
// by exact distance in the same (i, j) order, so the run is bit-identical to rebuilding the
// list every tick.
constexpr double kVerletSkin_m = 0.2;
constexpr int kContactIterations = 2;
// Up to this many robots, a sort-and-sweep along x costs less than re-indexing the grid
// at each rebuild (16 robots: ~0.3k instructions vs ~4k for grid rebuild + queries, callgrind).
constexpr size_t kAllPairsMaxRobots = 32;
// Telemetry: two bodies count as touching when their gap is below this (a contact solver
// leaves touching bodies a hair apart or overlapping).
constexpr double kTouchingGap_m = 0.002;
constexpr double kResourceCell_m = 0.5;  ///< cell of the resource grid
}  // namespace

WorldState::WorldState(const SimConfig& config)
    : config_(config),
      mover_(make_mover_constants(config.motion, static_cast<double>(config.run.ticks_per_second),
                                  config.arena.forage_half_m())),
      nest_radius_sq_(kNestRadius_m * kNestRadius_m),
      dt_s_(config.run.dt_s()),
      contact_solver_(contact_solver_params(config)),
      // ARGoS keeps the ring's range and the gripper's radius as float literals (0.1f, 0.01f).
      proximity_ring_(kRobotRadius_m,
                      static_cast<double>(static_cast<float>(config.motion.proximity_range_m)),
                      static_cast<double>(static_cast<float>(config.motion.gripper_radius_m)),
                      config.motion.sensor_inside_body),
      tick_motions_(make_tick_motion_table(mover_, config.run.dt_s(), kWheelBase_m)),
      motion_rng_(static_cast<std::uint64_t>(config.run.seed), StreamPurpose::kMotion) {
  clock.ticks_per_second = config.run.ticks_per_second;
  const auto seed = static_cast<std::uint64_t>(config.run.seed);
  Rng layout_rng(seed, StreamPurpose::kLayout);
  resource_positions = generate_resources(config.arena, config.resources, layout_rng);
  const double half = config.arena.half_m();
  resource_grid.rebuild(resource_positions, kResourceCell_m, {{-half, -half}, {half, half}});

  Rng placement_rng(seed, StreamPurpose::kPlacement);
  const auto poses = start_poses(config.swarm.robots, config.swarm.placement,
                                 config.swarm.spacing_m, config.arena, placement_rng);
  const double jitter = config.swarm.placement == Placement::kRandom ? 0.0 : config.swarm.jitter_m;
  for (const auto& pose : poses) {
    positions.push_back(pose.position);
    if (jitter > 0.0)
      positions.back() +=
          Vec2{placement_rng.uniform(-jitter, jitter), placement_rng.uniform(-jitter, jitter)};
    headings_rad.push_back(pose.heading_rad);
    heading_dirs.push_back(Vec2::from_polar(1.0, pose.heading_rad));
  }
  const size_t n = positions.size();
  movers.assign(n, MoverState{});  // target = nest centre, nest tolerances
  carried.assign(n, -1);
  failed.assign(n, 0);
  live_robots_ = static_cast<std::uint32_t>(n);
  schedule_failures(failure_times_s(config.failures, config.swarm.robots, seed));
  applied_wheels_.assign(n, Primitive::kStop);
  solver_index_.assign(n, -1);
  touching_.assign(n, 0);
  // A pair may touch within a tick if it is closer than contact plus what both can drive.
  const double close_m =
      2.0 * kRobotRadius_m + 2.0 * config.motion.forward_speed_mps * config.run.dt_s() + 0.001;
  close_sq_m2_ = close_m * close_m;
  sensing_movers_.assign(n, 0);
  expiring_movers_.assign(n, 0);
  planning_movers_.assign(n, 0);
  popping_movers_.assign(n, 0);
  // Cells no smaller than a proximity query, and no more than about four per robot, so a
  // small swarm does not pay for clearing thousands of empty cells every tick.
  neighbour_radius_m_ = 2.0 * kRobotRadius_m + config.motion.gripper_radius_m +
                        config.motion.proximity_range_m + kIndexMargin_m + kVerletSkin_m;
  const double reach_m = neighbour_radius_m_;
  const double sparse_cell_m = config.arena.size_m / std::sqrt(4.0 * static_cast<double>(n) + 1.0);
  robot_cell_m_ = std::max(reach_m, sparse_cell_m);
  robot_bounds_ = {{-half, -half}, {half, half}};
  find_neighbours();
  make_noise_streams();
}

void WorldState::make_noise_streams() {
  const NoiseParams& noise = config_.noise;
  const auto seed = static_cast<std::uint64_t>(config_.run.seed);
  const auto streams = [&](StreamPurpose purpose) {
    std::vector<Rng> rngs;
    for (std::uint32_t i = 0; i < robot_count(); ++i) rngs.emplace_back(seed, purpose, i);
    return rngs;
  };
  localisation_noise_ = noise.localisation();
  primitive_error_ = noise.motion_error();
  mover_.drive_error_sigma = noise.drive_error_sigma;
  mover_.turn_error_sigma = noise.turn_error_sigma;
  if (localisation_noise_) {
    localisation_rngs_ = streams(StreamPurpose::kLocalisationNoise);
    sensed_poses_.assign(robot_count(), SensedPose{});
    sensed_at_tick_.assign(robot_count(), -1);
  }
  if (noise.motion_error() || noise.wheel_slip())
    motion_error_rngs_ = streams(StreamPurpose::kMotionError);
  if (noise.proximity()) proximity_rngs_ = streams(StreamPurpose::kProximityNoise);
  if (noise.detection()) detection_rngs_ = streams(StreamPurpose::kDetectionNoise);
}

SensedPose WorldState::noisy_pose(std::uint32_t robot) {
  if (sensed_at_tick_[robot] == clock.tick) return sensed_poses_[robot];
  const NoiseParams& noise = config_.noise;
  Rng& rng = localisation_rngs_[robot];
  SensedPose pose{positions[robot], headings_rad[robot]};
  if (noise.position_sigma_m > 0.0) {
    pose.position.x += rng.normal01() * noise.position_sigma_m;
    pose.position.y += rng.normal01() * noise.position_sigma_m;
  }
  if (noise.heading_sigma_rad > 0.0)
    pose.heading_rad = wrap_pi(pose.heading_rad + rng.normal01() * noise.heading_sigma_rad);
  sensed_poses_[robot] = pose;
  sensed_at_tick_[robot] = clock.tick;
  return pose;
}

Vec2 WorldState::obstacle_vector(std::uint32_t robot) {
  if (proximity_rngs_.empty())
    return proximity_ring_.collision_vector(robot, positions, heading_dirs,
                                            in_reach_.of(robot, neighbours_));
  const ProximityNoise noise{config_.noise.proximity_sigma,
                             config_.noise.proximity_miss_probability, &proximity_rngs_[robot]};
  return proximity_ring_.collision_vector(robot, positions, heading_dirs,
                                          in_reach_.of(robot, neighbours_), &noise);
}

bool WorldState::neighbours_stale() const {
  const double limit_sq = 0.25 * kVerletSkin_m * kVerletSkin_m;
  double worst_sq = 0.0;
  for (size_t i = 0; i < positions.size(); ++i)
    worst_sq = std::max(worst_sq, distance_sq(positions[i], listed_positions_[i]));
  return worst_sq > limit_sq;
}

void WorldState::find_neighbours() {
  listed_positions_ = positions;
  if (positions.size() <= kAllPairsMaxRobots) {
    neighbours_.build_sweep(positions, neighbour_radius_m_);
    return;
  }
  robot_grid_.rebuild(positions, robot_cell_m_, robot_bounds_);
  neighbours_.build(positions, robot_grid_, neighbour_radius_m_);
}

bool WorldState::finished(const RunParams& run) const {
  const auto total = static_cast<std::int64_t>(resource_positions.size());
  if (run.stop_after_pickups > 0 && picked_up >= run.stop_after_pickups) return true;
  if (live_robots_ == 0) return true;  // every robot failed: nothing can change any more
  // A dropped resource is on the floor again; a lost one no longer exists.
  return run.end_condition == EndCondition::kLastPickup ? picked_up - dropped >= total
                                                        : delivered + lost >= total;
}

void WorldState::schedule_failures(const std::vector<double>& times_s) {
  const auto tps = static_cast<double>(clock.ticks_per_second);
  for (std::uint32_t i = 0; i < times_s.size(); ++i) {
    // The first tick whose time is at or after the failure time (tick 1 is the first).
    if (!(times_s[i] * tps < static_cast<double>(INT64_MAX / 2))) continue;  // never
    const auto tick =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(times_s[i] * tps)));
    failure_queue_.emplace_back(tick, i);
  }
  // Latest first, and among equal ticks the highest id first: robots fail in id order.
  std::sort(failure_queue_.begin(), failure_queue_.end(), std::greater<>());
  next_failure_tick_ = failure_queue_.empty() ? INT64_MAX : failure_queue_.back().first;
}

void WorldState::fail_robots_due() {
  while (!failure_queue_.empty() && failure_queue_.back().first <= clock.tick) {
    fail_robot(failure_queue_.back().second);
    failure_queue_.pop_back();
  }
  next_failure_tick_ = failure_queue_.empty() ? INT64_MAX : failure_queue_.back().first;
}

void WorldState::fail_robot(std::uint32_t robot) {
  failed[robot] = 1;
  --live_robots_;
  // Wheels at 0 from this tick on, without the drive's one-tick lag: it stops where it is.
  mover_stop(movers[robot]);
  movers[robot].wheels = Primitive::kStop;
  applied_wheels_[robot] = Primitive::kStop;
  FailureEvent event{clock.time_s,       static_cast<std::int32_t>(robot),
                     positions[robot],   carried[robot],
                     FailedCarry::kNone, {}};
  if (carried[robot] >= 0) {
    if (config_.failures.carried == CarriedOnFailure::kLose) {
      event.carry = FailedCarry::kLost;
      ++lost;
    } else {
      // In front of the robot, where its gripper held it: at its centre, under its body, no
      // other robot could come near enough to sense it.
      const double reach_m = kRobotRadius_m + config_.resources.item_radius_m;
      const double limit_m = config_.arena.half_m() - config_.resources.item_radius_m;
      Vec2 at = positions[robot] + heading_dirs[robot] * reach_m;
      at = {std::clamp(at.x, -limit_m, limit_m), std::clamp(at.y, -limit_m, limit_m)};
      return_to_floor(carried[robot], at);
      event.carry = FailedCarry::kDropped;
      event.resource_position = at;
      ++dropped;
    }
    carried[robot] = -1;
  }
  failures.push_back(event);
}

void WorldState::return_to_floor(std::int32_t resource, Vec2 position) {
  std::vector<UniformGrid::Index> off_floor;
  for (UniformGrid::Index i = 0; i < resource_grid.size(); ++i)
    if (!resource_grid.contains(i) && i != static_cast<UniformGrid::Index>(resource))
      off_floor.push_back(i);
  resource_positions[static_cast<std::size_t>(resource)] = position;
  const double half = config_.arena.half_m();
  resource_grid.rebuild(resource_positions, kResourceCell_m, {{-half, -half}, {half, half}});
  for (const UniformGrid::Index i : off_floor) resource_grid.remove(i);
}

void WorldState::advance_clock() {
  ++clock.tick;
  clock.time_s = static_cast<double>(clock.tick) * dt_s_;
  clock.half_second = clock.tick % (clock.ticks_per_second / 2) == 0;
}

void WorldState::move_robots() {
  const bool dynamics2d = config_.motion.contact_model == ContactModel::kDynamics2d;
  if (dynamics2d) gather_contact_bodies();
  if (config_.noise.wheel_slip())
    integrate_primitives_with_slip(positions, headings_rad, heading_dirs, movers, applied_wheels_,
                                   tick_motions_, kWheelBase_m, config_.noise.wheel_slip_sigma,
                                   motion_error_rngs_);
  else
    integrate_primitives(positions, headings_rad, heading_dirs, movers, applied_wheels_,
                         tick_motions_);
  if (dynamics2d) solve_contacts();
  if (neighbours_stale()) find_neighbours();
  if (!dynamics2d)
    resolve_contacts(positions, kRobotRadius_m, config_.arena.half_m(), neighbours_,
                     kContactIterations);
  else
    keep_inside_arena(positions, kRobotRadius_m, config_.arena.half_m());
  const double touching_m = 2.0 * kRobotRadius_m + kTouchingGap_m;
  const std::uint32_t touching_pairs =
      in_reach_.build(neighbours_, positions, proximity_ring_.reach_sq_m2(),
                      touching_m * touching_m, &close_pairs_, close_sq_m2_);
  if (touching_pairs > 0) count_touching_robots(touching_m * touching_m);
}

void WorldState::count_touching_robots(double touching_sq_m2) {
  // Robots touching at least one other, as the instrumented ARGoS runs count them (a robot
  // touching two counts once); the touching pairs are among the close ones.
  for (const auto& [i, j] : close_pairs_) {
    if (distance_sq(positions[i], positions[j]) >= touching_sq_m2) continue;
    for (const std::uint32_t robot : {i, j}) {
      touching_robot_ticks_ += !touching_[robot];
      touching_[robot] = 1;
    }
  }
  for (const auto& [i, j] : close_pairs_) touching_[i] = touching_[j] = 0;
}

void WorldState::gather_contact_bodies() {
  solver_bodies_.clear();
  solver_pairs_.clear();
  if (close_pairs_.empty() && unsettled_.empty()) return;  // most ticks
  const auto linear = [](WheelCommand w) { return 0.5 * (w.left_mps + w.right_mps); };
  const auto angular = [](WheelCommand w) { return (w.right_mps - w.left_mps) / kWheelBase_m; };
  const auto add = [&](std::uint32_t robot) {
    if (solver_index_[robot] >= 0) return static_cast<std::uint32_t>(solver_index_[robot]);
    SolverBody body;
    body.robot = robot;
    body.position = positions[robot];
    // A body that moved freely last tick has the velocity of its wheels (make_tick_motion_table).
    body.velocity =
        heading_dirs[robot] * linear(mover_.speeds[static_cast<int>(applied_wheels_[robot])]);
    const WheelCommand now = mover_.speeds[static_cast<int>(movers[robot].wheels)];
    body.drive_velocity = heading_dirs[robot] * linear(now);
    body.spin_rad_per_s = angular(now);
    solver_index_[robot] = static_cast<std::int32_t>(solver_bodies_.size());
    solver_bodies_.push_back(body);
    return static_cast<std::uint32_t>(solver_bodies_.size() - 1);
  };
  // Bodies still catching up with their wheels after a contact keep their velocity and impulse.
  for (const SolverBody& left : unsettled_) {
    const std::uint32_t k = add(left.robot);
    solver_bodies_[k].velocity = left.velocity;
    solver_bodies_[k].drive_impulse = left.drive_impulse;
  }
  for (const auto& [i, j] : close_pairs_) {
    const std::uint32_t a = add(i), b = add(j);
    solver_pairs_.emplace_back(std::min(a, b), std::max(a, b));
  }
}

void WorldState::solve_contacts() {
  unsettled_.clear();
  if (solver_bodies_.empty()) {
    contact_solver_.skip_tick();
    return;
  }
  contact_solver_.solve(solver_bodies_, solver_pairs_);
  for (const SolverBody& body : solver_bodies_) {
    positions[body.robot] = body.position;
    solver_index_[body.robot] = -1;
    if (distance_sq(body.velocity, body.drive_velocity) > 1e-24) unsettled_.push_back(body);
  }
}

void WorldState::apply_command(std::uint32_t robot, const Command& command) {
  if (command.pickup >= 0 && carried[robot] < 0 &&
      resource_grid.contains(static_cast<UniformGrid::Index>(command.pickup))) {
    resource_grid.remove(static_cast<UniformGrid::Index>(command.pickup));
    carried[robot] = command.pickup;
    ++picked_up;
    events.push_back({clock.time_s, EventKind::kPickup, static_cast<std::int32_t>(robot),
                      command.pickup, positions[robot]});
  }
  if (command.deliver && carried[robot] >= 0) {
    ++delivered;
    events.push_back({clock.time_s, EventKind::kDelivery, static_cast<std::int32_t>(robot),
                      carried[robot], positions[robot]});
    carried[robot] = -1;
  }
  if (command.stop) mover_stop(movers[robot]);
  if (command.set_target)
    mover_set_target(movers[robot], mover_, command.target, command.heading_to_nest,
                     sensed_pose(robot).position, motion_rng_, motion_error_rng(robot));
}

void WorldState::step_movers() {
  // The failure check is made once per tick: without failures the loop is the plain one.
  if (any_failed())
    step_movers_of<true>();
  else
    step_movers_of<false>();
}

template <bool kSkipFailed>
void WorldState::step_movers_of() {
  const MoverConstants& mover = mover_;
  // Most robots, most ticks: nothing within proximity reach and a primitive still running,
  // which only counts down. That case is done here for all robots without a branch (which
  // robot takes it is as good as random to a branch predictor). The others go to lists by
  // phase, stepped after: robots between primitives (expiring, planning, popping: exactly
  // mover_step_general's paths without an obstacle) and robots that sense a neighbour.
  std::uint32_t sensing = 0, expiring = 0, planning = 0, popping = 0;
  for (std::uint32_t i = 0; i < robot_count(); ++i) {
    if constexpr (kSkipFailed)
      if (failed[i]) continue;  // wheels stay at 0; nothing plans or avoids any more
    MoverState& m = movers[i];
    const bool senses = in_reach_.any(i);
    const bool stopped = m.current == Primitive::kStop;
    const bool running = !stopped & (m.ticks_left > 0);
    const bool quiet = !senses & running;
    m.ticks_left -= quiet;
    const Primitive keep_or_run[2] = {m.wheels, m.current};
    m.wheels = keep_or_run[quiet];
    // Branch-free appends: each list holds the robots of one phase.
    const bool needs_plan = mover_needs_plan(m);
    sensing_movers_[sensing] = i;
    sensing += senses;
    expiring_movers_[expiring] = i;
    expiring += !senses & !stopped & !running;
    planning_movers_[planning] = i;
    planning += !senses & stopped & needs_plan;
    popping_movers_[popping] = i;
    popping += !senses & stopped & !needs_plan;
  }
  // The planner plans from the pose the robot believes it has (sensed_pose), as
  // CPFA-ARGoS's BaseController plans from its positioning sensor.
  for (std::uint32_t k = 0; k < expiring; ++k) mover_expire(movers[expiring_movers_[k]], mover);
  for (std::uint32_t k = 0; k < planning; ++k) {
    const std::uint32_t i = planning_movers_[k];
    const SensedPose pose = sensed_pose(i);
    mover_plan(movers[i], mover, pose.position, pose.heading_rad, motion_error_rng(i));
  }
  for (std::uint32_t k = 0; k < popping; ++k) {
    const std::uint32_t i = popping_movers_[k];
    mover_pop(movers[i], mover, motion_error_rng(i));
  }
  for (std::uint32_t k = 0; k < sensing; ++k) {
    const std::uint32_t i = sensing_movers_[k];
    const Vec2 obstacle = obstacle_vector(i);
    const SensedPose pose = sensed_pose(i);
    mover_step(movers[i], mover, pose.position, pose.heading_rad, obstacle, motion_error_rng(i));
  }
}

SceneInfo WorldState::scene_info() const {
  SceneInfo scene;
  scene.arena_size_m = config_.arena.size_m;
  scene.nest_radius_m = kNestRadius_m;
  scene.robot_radius_m = kRobotRadius_m;
  scene.ticks_per_second = static_cast<double>(config_.run.ticks_per_second);
  scene.algorithm = Registry::names.at(static_cast<std::size_t>(config_.swarm.algorithm));
  scene.resources = resource_positions;
  return scene;
}

Snapshot WorldState::snapshot() const {
  Snapshot s;
  s.tick = clock.tick;
  s.time_s = clock.time_s;
  s.robots.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    auto& r = s.robots[i];
    r.position = positions[i];
    r.heading_rad = headings_rad[i];
    r.carrying = carried[i] >= 0;
    r.failed = failed[i] != 0;
    r.has_target = true;
    r.target = movers[i].target;
  }
  return s;
}

RunResult WorldState::result() const {
  RunResult r;
  r.seed = config_.run.seed;
  r.resources = static_cast<std::int64_t>(resource_positions.size());
  r.sim_time_s = clock.time_s;
  r.ticks = clock.tick;
  r.collected = delivered;
  r.picked_up = picked_up;
  r.events = events;
  r.failures = failures;
  const auto pickups = r.pickup_times_s();
  const auto deliveries = r.delivery_times_s();
  // A dropped resource picked up again counts once, at its first pickup.
  r.pickup_milestones_s =
      compute_milestones(dropped > 0 ? first_pickup_times_s(events) : pickups, r.resources);
  r.delivery_milestones_s = compute_milestones(deliveries, r.resources);
  if (!pickups.empty()) r.last_pickup_s = pickups.back();
  if (delivered + lost == r.resources && !deliveries.empty()) r.completion_s = deliveries.back();
  return r;
}

void WorldState::append_motion_extras(std::vector<std::pair<std::string, double>>& extras) const {
  std::int64_t collisions = 0;
  for (const auto& m : movers) collisions += m.collisions;
  extras.emplace_back("avoidance_manoeuvres", static_cast<double>(collisions));
  // Robot-seconds spent touching at least one other robot.
  extras.emplace_back("contact_robot_s", static_cast<double>(touching_robot_ticks_) * dt_s_);
  const auto carry = carry_durations_s(events);
  extras.emplace_back("carry_median_s", carry.empty() ? std::nan("") : median_of(carry));
  extras.emplace_back("carry_mean_s", carry.empty() ? std::nan("") : mean_of(carry));
  // Only with the failures section on, so runs without failures keep their extras.
  if (config_.failures.enabled()) {
    extras.emplace_back("robots_failed", static_cast<double>(failures.size()));
    extras.emplace_back("resources_dropped", static_cast<double>(dropped));
    extras.emplace_back("resources_lost", static_cast<double>(lost));
  }
}

}  // namespace sf
