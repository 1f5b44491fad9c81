#pragma once
// Mutable state of one run that is not controller memory: clock, robot bodies and movers
// (structure of arrays indexed by robot id), resources, events. Everything a run needs to
// continue bit for bit lives here, in the controller, or in the nest.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "core/rng.h"
#include "core/vec2.h"
#include "motion/contact_solver.h"
#include "motion/mover.h"
#include "motion/neighbours.h"
#include "motion/physics.h"
#include "sim/run_result.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"
#include "spatial/uniform_grid.h"

namespace sf {

/// A robot's pose as its controller and planner see it.
struct SensedPose {
  Vec2 position;
  double heading_rad = 0.0;
};

class WorldState {
 public:
  explicit WorldState(const SimConfig& config);
  WorldState(const WorldState&) = delete;
  WorldState& operator=(const WorldState&) = delete;

  std::uint32_t robot_count() const { return static_cast<std::uint32_t>(positions.size()); }
  bool in_nest(std::uint32_t robot) const { return positions[robot].norm_sq() < nest_radius_sq_; }
  bool finished(const RunParams& run) const;

  void advance_clock();
  /// Failure phase (docs/failures.md): the robots whose failure time has come stop for good.
  /// One comparison per tick when none is due.
  void fail_due_robots() {
    if (clock.tick >= next_failure_tick_) fail_robots_due();
  }
  /// True once some robot has failed: the controller and mover phases then skip failed robots.
  bool any_failed() const { return live_robots_ < robot_count(); }
  std::uint32_t live_robots() const { return live_robots_; }
  /// Physics phase: wheel commands of the last tick, contacts, spatial re-index.
  void move_robots();
  /// Applies a controller command: pickup, delivery, stop, new target.
  void apply(std::uint32_t robot, const Command& command) {
    const bool retarget =
        command.set_target &&
        !mover_target_unchanged(movers[robot], mover_, command.target, command.heading_to_nest);
    if (command.pickup >= 0 || command.deliver || command.stop || retarget)
      apply_command(robot, command);
  }
  /// Mover phase: collision avoidance and primitives for every robot; writes the wheel
  /// commands the physics applies next tick.
  void step_movers();
  /// The mover's per-run constants (speeds, tolerances, forage square), made once.
  const MoverConstants& mover() const { return mover_; }
  /// What the robot's localisation reports this tick: its true pose, or with
  /// noise.position_sigma_m / heading_sigma_rad a noisy reading, drawn the first time it is
  /// asked for in a tick (controller step, set target or plan: all see the same reading).
  SensedPose sensed_pose(std::uint32_t robot) {
    if (!localisation_noise_) return {positions[robot], headings_rad[robot]};
    return noisy_pose(robot);
  }
  /// The robot's resource sensor for this tick's controller step (at its true position).
  ResourceScan resource_scan(std::uint32_t robot) {
    if (detection_rngs_.empty()) return {resource_sensor, positions[robot]};
    return {resource_sensor, positions[robot], &detection_rngs_[robot],
            config_.noise.detection_miss_probability};
  }
  /// CPFA collision vector of the noise-free proximity ring (robot frame).
  Vec2 proximity(std::uint32_t robot) const {
    if (!in_reach_.any(robot)) return {};  // most robots, most ticks
    return proximity_ring_.collision_vector(robot, positions, heading_dirs,
                                            in_reach_.of(robot, neighbours_));
  }

  SceneInfo scene_info() const;
  Snapshot snapshot() const;
  RunResult result() const;
  /// Telemetry of the bodies and resources: avoidance manoeuvres, time in contact,
  /// pickup-to-delivery durations.
  void append_motion_extras(std::vector<std::pair<std::string, double>>& extras) const;

  TickClock clock;
  // Robots (index = robot id).
  std::vector<Vec2> positions;
  std::vector<double> headings_rad;
  std::vector<Vec2> heading_dirs;  ///< (cos, sin) of headings_rad
  std::vector<MoverState> movers;
  std::vector<std::int32_t> carried;  ///< resource id or -1
  std::vector<std::uint8_t> failed;   ///< 1 once the robot has failed (docs/failures.md)
  // Resources (index = resource id, fixed layout).
  std::vector<Vec2> resource_positions;
  UniformGrid resource_grid;  ///< live = still on the floor
  ResourceSensor resource_sensor{resource_grid};
  std::int64_t picked_up = 0;
  std::int64_t delivered = 0;
  std::vector<ResourceEvent> events;
  std::vector<FailureEvent> failures;
  std::int64_t dropped = 0;  ///< resources put back on the floor by a failed robot
  std::int64_t lost = 0;     ///< resources removed from the run with a failed robot

 private:
  template <bool kSkipFailed>
  void step_movers_of();
  void schedule_failures(const std::vector<double>& times_s);
  void fail_robots_due();
  void fail_robot(std::uint32_t robot);
  /// Puts `resource` back on the floor at `position` (the grid supports only removal, so it
  /// is rebuilt with the others' removals: a rare event).
  void return_to_floor(std::int32_t resource, Vec2 position);
  /// True once some robot has moved half the Verlet skin since the list was built.
  bool neighbours_stale() const;
  void apply_command(std::uint32_t robot, const Command& command);
  SensedPose noisy_pose(std::uint32_t robot);
  /// The robot's motion-error stream when primitives' durations have an error, else null.
  Rng* motion_error_rng(std::uint32_t robot) {
    return primitive_error_ ? &motion_error_rngs_[robot] : nullptr;
  }
  /// Collision vector of robot i for its mover, with the ring's reading noise if set.
  Vec2 obstacle_vector(std::uint32_t robot);
  void make_noise_streams();
  void find_neighbours();
  /// Adds the robots touching another this tick to the telemetry.
  void count_touching_robots(double touching_sq_m2);
  /// dynamics2d contacts: the bodies that may touch this tick, as they start it.
  void gather_contact_bodies();
  /// ... and their motion through the tick (after the free motion of integrate_primitives).
  void solve_contacts();

  const SimConfig& config_;
  MoverConstants mover_;
  double nest_radius_sq_;
  double dt_s_;
  UniformGrid robot_grid_;
  NeighbourList neighbours_;  ///< Verlet list: pairs within reach + skin, rebuilt when stale
  std::vector<Vec2> listed_positions_;  ///< positions when neighbours_ was built
  ReachLists in_reach_;  ///< robots within proximity reach, after this tick's contacts
  std::int64_t touching_robot_ticks_ = 0;  ///< telemetry: robots touching another, over ticks
  std::vector<std::uint8_t> touching_;     ///< count_touching_robots scratch
  // dynamics2d contacts (MotionParams::contact_model).
  ContactSolver contact_solver_;
  std::vector<NeighbourList::Pair> close_pairs_;   ///< may touch next tick (robot ids)
  std::vector<SolverBody> solver_bodies_;          ///< this tick's, scratch
  std::vector<ContactSolver::Pair> solver_pairs_;  ///< indices into solver_bodies_, scratch
  std::vector<std::int32_t> solver_index_;         ///< robot -> index in solver_bodies_, or -1
  std::vector<SolverBody> unsettled_;  ///< solved bodies whose velocity is not yet the command
  double close_sq_m2_ = 0.0;
  std::vector<std::uint32_t> sensing_movers_;   ///< step_movers scratch
  std::vector<std::uint32_t> expiring_movers_;  ///< step_movers scratch
  std::vector<std::uint32_t> planning_movers_;  ///< step_movers scratch
  std::vector<std::uint32_t> popping_movers_;   ///< step_movers scratch
  ProximityRing proximity_ring_;
  TickMotionTable tick_motions_;           ///< per tick, by the last and this tick's wheel speeds
  std::vector<Primitive> applied_wheels_;  ///< wheel speeds each body moved with last tick
  GridBounds robot_bounds_;
  double robot_cell_m_;
  double neighbour_radius_m_;
  Rng motion_rng_;
  // Noise (config.noise): streams per robot, empty when their noise is off.
  bool localisation_noise_ = false;
  bool primitive_error_ = false;  ///< drive or turn duration error
  std::vector<Rng> localisation_rngs_;
  std::vector<Rng> motion_error_rngs_;  ///< primitive durations and wheel slip
  std::vector<Rng> proximity_rngs_;
  std::vector<Rng> detection_rngs_;
  std::vector<SensedPose> sensed_poses_;      ///< this tick's reading, when localisation is noisy
  std::vector<std::int64_t> sensed_at_tick_;  ///< tick of each robot's reading (-1: none yet)
  // Failures: (tick, robot) still to come, latest first, so the next is at the back.
  std::vector<std::pair<std::int64_t, std::uint32_t>> failure_queue_;
  std::int64_t next_failure_tick_ = INT64_MAX;
  std::uint32_t live_robots_ = 0;
};

}  // namespace sf
