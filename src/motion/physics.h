#pragma once
// Foot-bot body physics on plain arrays: differential-drive kinematics of the mover's
// primitives, robot-robot and robot-arena contact resolution, and the 24-ray IR proximity ring.
#include <array>
#include <cstdint>
#include <span>

#include "core/vec2.h"
#include "motion/mover.h"
#include "motion/neighbours.h"

namespace sf {

/// What one tick of a constant wheel command does to a body: drive advance_m along the
/// heading, turn by heading_step_rad, and rotate the heading vector by (cos_step, sin_step).
/// The mover's primitives are pure drives or pure turns, which the mid-point rule integrates
/// exactly; a drive's rotation is the identity.
struct TickMotion {
  double advance_m = 0.0;
  double heading_step_rad = 0.0;
  double cos_step = 1.0;
  double sin_step = 0.0;
};
/// Throws std::invalid_argument for wheel speeds that both drive and turn.
TickMotion tick_motion(WheelCommand wheels, double dt_s, double wheel_base_m);
/// tick_motion of each primitive's wheel speeds, indexed by Primitive.
std::array<TickMotion, 4> make_tick_motions(const MoverConstants& mover, double dt_s,
                                            double wheel_base_m);

/// Integrates one tick of every robot's mover output (MoverState::wheels). `heading_dirs`
/// caches (cos, sin) of each heading: a drive reuses it, a turn rotates it.
void integrate_primitives(std::span<Vec2> positions, std::span<double> headings_rad,
                          std::span<Vec2> heading_dirs, std::span<const MoverState> movers,
                          const std::array<TickMotion, 4>& motions);

/// Pushes overlapping discs apart (half the overlap each, lower id first) and keeps every
/// robot inside the arena square [-half, half]^2. `near` must hold every pair that can
/// touch (built with a radius of at least 2 radius_m plus any drift since it was built).
void resolve_contacts(std::span<Vec2> positions, double radius_m, double arena_half_m,
                      const NeighbourList& near, int iterations);

/// The foot-bot proximity ring: 24 IR sensors at 7.5 + 15 k degrees, range `range_m`,
/// mounted on the body radius. Built once per run: it tabulates, for each distance to another
/// body, the widest bearing offset at which a sensor ray can still hit it, so a neighbour costs
/// the two or three rays that can see it rather than all 24.
class ProximityRing {
 public:
  ProximityRing(double radius_m, double range_m);

  /// CPFA's collision vector: the average over all sensors of reading x unit vector, in the
  /// robot frame (x = forward). Zero when nothing is in range. `near` must hold every robot
  /// within 2 radius_m + range_m of `robot` (it may hold more).
  Vec2 collision_vector(std::uint32_t robot, std::span<const Vec2> positions, Vec2 heading_dir,
                        const NeighbourList& near) const {
    return collision_vector(robot, positions, heading_dir, near.of(robot));
  }
  /// The same from the candidate robots `others` (any order gives the same result only if
  /// ascending: the readings are summed sensor by sensor, but each is the max over others).
  Vec2 collision_vector(std::uint32_t robot, std::span<const Vec2> positions, Vec2 heading_dir,
                        std::span<const std::uint32_t> others) const;

  /// Squared centre distance beyond which another body cannot be sensed.
  double reach_sq_m2() const { return reach_sq_m2_; }

  static constexpr int kSensors = 24;
  static constexpr int kWindowBuckets = 64;
  static constexpr int kOverlapBuckets = 32;

 private:
  double radius_m_;
  double range_m_;
  double contact_sq_m2_;  ///< (2 radius)^2: closer bodies overlap and get the whole ring
  double reach_sq_m2_;    ///< (2 radius + range)^2: farther bodies are out of range
  double buckets_per_m2_;
  /// Half-width, in sensor spacings, of the bearing window in which a ray can hit a body at
  /// squared distance in bucket b (the bucket's nearest edge, plus a margin).
  std::array<double, kWindowBuckets> half_window_sensors_;
  /// The same for overlapping bodies, by squared distance in [0, (2 radius)^2).
  double overlap_buckets_per_m2_;
  std::array<double, kOverlapBuckets> overlap_half_window_sensors_;
  /// Half-width of the window for a body at this squared centre distance.
  double half_window_sensors(double centre_norm_sq) const;
};

/// ARGoS foot-bot proximity reading for an obstacle at distance d from the sensor.
double proximity_reading(double distance_m);

}  // namespace sf
