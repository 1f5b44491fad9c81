#pragma once
// Robot-robot contacts as ARGoS's dynamics2d engine resolves them (chipmunk 6): each tick is
// a number of physics steps; a step first moves every body with its velocity, then finds the
// overlapping pairs and solves velocities by sequential impulses: contacts (no restitution,
// Coulomb friction, no position correction within chipmunk's 0.1 m collision slop) and, per
// robot, the differential-steering joint that drags the body toward its wheel velocity with a
// bounded force (a pivot of drive_max_force_n). So a robot that drives into another does not
// shove it aside: both joints pull with the same bounded force, and the pusher stalls, or
// slides along the other where the contact is oblique enough for friction to give way.
// Rotation is left to the mover: the foot-bot's angular joint (150 N m) is far stronger than
// any contact torque, so a body turns as commanded (physics.h) whatever touches it.
//
// Only robots that may touch within the tick go through the solver (the caller picks them);
// every other robot moves by the per-tick table of make_tick_motion_table, which is what the
// same steps give a body that touches nothing.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/vec2.h"

namespace sf {

struct ContactSolverParams {
  int steps = 10;           ///< physics steps per tick (ARGoS: the engine's iterations)
  int iterations = 10;      ///< solver iterations per step (ARGoS: the same attribute)
  double step_s = 0.00625;  ///< tick / steps
  double mass_kg = 1.68;
  double max_drive_impulse_ns = 15.0 * 0.00625;  ///< drive force x step
  double friction = 0.49;                        ///< chipmunk: product of both shapes' 0.7
  double radius_m = 0.085036758;
};

/// A robot in the solve. The caller fills every field but the solved ones; the solver moves
/// `position` and `velocity` through the tick and keeps `drive_impulse` for the next.
struct SolverBody {
  std::uint32_t robot = 0;
  Vec2 position;
  Vec2 velocity;                ///< world frame; at the start of the tick, then at its end
  Vec2 drive_velocity;          ///< the wheel speeds' velocity for this tick (world frame)
  Vec2 drive_impulse;           ///< accumulated drive-joint impulse of the last step (warm start)
  double spin_rad_per_s = 0.0;  ///< angular velocity, for the surface speed at a contact
};

class ContactSolver {
 public:
  using Pair = std::pair<std::uint32_t, std::uint32_t>;

  explicit ContactSolver(const ContactSolverParams& params) : p_(params) {}

  /// Steps `bodies` through one tick. `pairs` index `bodies` (first < second) and hold every
  /// pair that can touch during the tick. Contact impulses are kept between steps and ticks
  /// by robot pair, as chipmunk's arbiters, for its warm start.
  void solve(std::span<SolverBody> bodies, std::span<const Pair> pairs);

  /// A tick in which no body needed the solver: no contact persists into the next one.
  void skip_tick() { touching_.clear(); }

  /// Pairs in contact at the end of the last solve (robot ids), for tests.
  std::size_t touching() const { return touching_.size(); }

 private:
  struct Arbiter {
    std::uint32_t a = 0, b = 0;  ///< indices into the bodies
    Vec2 normal;                 ///< from a to b
    double normal_impulse = 0.0;
    double tangent_impulse = 0.0;
    bool touching = false;
  };
  struct CachedContact {
    std::uint64_t key = 0;  ///< robot pair
    double normal_impulse = 0.0;
    double tangent_impulse = 0.0;
  };
  void detect(std::span<const SolverBody> bodies);
  void apply_impulse(std::span<SolverBody> bodies, Arbiter& arbiter, double normal_delta,
                     double tangent_delta) const;
  /// One sweep's impulse on a contact or a drive joint; true if it changed the impulse.
  bool solve_contact(std::span<SolverBody> bodies, Arbiter& arbiter) const;
  bool solve_drive(SolverBody& body) const;

  ContactSolverParams p_;
  std::vector<Arbiter> arbiters_;
  std::vector<CachedContact> touching_;  ///< sorted by key: contacts at the end of the last tick
};

}  // namespace sf
