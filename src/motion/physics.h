#pragma once
// Foot-bot body physics on plain arrays: differential-drive kinematics of the mover's
// primitives, robot-robot and robot-arena contact resolution, and the 24-ray IR proximity ring.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/rng.h"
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

/// What a tick does to a body, by the wheel speeds of the last tick and of this one (both a
/// Primitive's): index = 4 * previous + current.
using TickMotionTable = std::array<TickMotion, 16>;
inline std::size_t tick_motion_index(Primitive previous, Primitive current) {
  return 4 * static_cast<std::size_t>(previous) + static_cast<std::size_t>(current);
}
/// The table of the configured drive model (MotionParams::drive_model). `ideal`: a tick moves
/// exactly as its wheel speeds say (tick_motion), whatever came before. `dynamics2d` (ARGoS):
/// the tick is `physics_substeps` steps that each first move the body with the velocity it
/// has, then drag that velocity toward the wheel speeds through a joint of bounded force
/// (chipmunk's cpSpaceStep order, ARGoS's velocity control: a linear pivot of
/// drive_max_force_n on robot_mass_kg, an angular gear whose torque limit is far above what a
/// foot-bot turn needs, so it reaches the turn rate in one step). So the first step of a
/// tick still moves with the last tick's velocity, and a drive starts and ends over a few
/// steps. Throws std::invalid_argument if a drive cannot reach its speed within one tick.
TickMotionTable make_tick_motion_table(const MoverConstants& mover, double dt_s,
                                       double wheel_base_m);

/// Why make_tick_motion_table would refuse these settings (the dynamics2d table assumes a drive
/// reaches its speed within one tick: drive_max_force_n x dt >= robot_mass_kg x speed), as a
/// one-line message naming the keys, or nothing.
std::optional<std::string> drive_model_problem(const MotionParams& params,
                                               std::int64_t ticks_per_second);

/// Integrates one tick of every robot's mover output (MoverState::wheels), given the wheel
/// speeds the body had last tick (`applied`, updated to this tick's). `heading_dirs` caches
/// (cos, sin) of each heading: a drive reuses it, a turn rotates it.
void integrate_primitives(std::span<Vec2> positions, std::span<double> headings_rad,
                          std::span<Vec2> heading_dirs, std::span<const MoverState> movers,
                          std::span<Primitive> applied, const TickMotionTable& motions);

/// integrate_primitives with wheel slip (noise.wheel_slip_sigma > 0): each tick a moving
/// body's two wheel travels (from its TickMotion: advance -+ half the wheel base x turn) each
/// lose a fraction |N(0, sigma)| clipped to [0, 1], drawn from the robot's motion-error stream
/// (left, then right; nothing is drawn for a body at rest), and the body moves by what is left
/// (mid-point rule: a drive that turns advances along the mean heading of the tick).
void integrate_primitives_with_slip(std::span<Vec2> positions, std::span<double> headings_rad,
                                    std::span<Vec2> heading_dirs,
                                    std::span<const MoverState> movers,
                                    std::span<Primitive> applied, const TickMotionTable& motions,
                                    double wheel_base_m, double slip_sigma,
                                    std::span<Rng> slip_rngs);

/// Keeps every robot centre inside [-(half - radius), half - radius]^2.
void keep_inside_arena(std::span<Vec2> positions, double radius_m, double arena_half_m);

/// Pushes overlapping discs apart (half the overlap each, lower id first) and keeps every
/// robot inside the arena square [-half, half]^2. `near` must hold every pair that can
/// touch (built with a radius of at least 2 radius_m plus any drift since it was built).
void resolve_contacts(std::span<Vec2> positions, double radius_m, double arena_half_m,
                      const NeighbourList& near, int iterations);

/// Reading noise of the IR ring (noise.proximity_sigma, noise.proximity_miss_probability) and
/// the robot's stream (StreamPurpose::kProximityNoise). It acts on the sensors that see
/// something, in ascending sensor order: first a miss (one draw if the probability is set:
/// the sensor reads 0), then an additive Gaussian error (one draw if sigma is set), the
/// result clipped to [0, 1]. A sensor with nothing in range reads 0 exactly (no ghost
/// obstacles), so a robot with nobody in reach draws nothing.
struct ProximityNoise {
  double sigma = 0.0;
  double miss_probability = 0.0;
  Rng* rng = nullptr;
  /// The noisy reading, or 0 for a missed detection.
  double apply(double reading) const;
};

/// The foot-bot proximity ring: 24 IR sensors at 7.5 + 15 k degrees, range `range_m`,
/// mounted on the body radius. A ray hits another robot's body (a disc of the same radius)
/// where chipmunk's circle segment query does: the first crossing within range. With
/// `nose_radius_m` > 0 it also hits the other robot's gripper, a disc of that radius centred
/// on the front edge of its body (ARGoS's foot-bot model adds one to the physics space, and
/// segment queries see it). Built once per run: it tabulates, for each distance to another
/// body, the widest bearing offset at which a sensor ray can still hit it, so a neighbour costs
/// the two or three rays that can see it rather than all 24.
class ProximityRing {
 public:
  ProximityRing(double radius_m, double range_m, double nose_radius_m = 0.0,
                InsideBody inside = InsideBody::kNothing);

  /// CPFA's collision vector: the average over all sensors of reading x unit vector, in the
  /// robot frame (x = forward). Zero when nothing is in range. `others` are the candidate
  /// robots, ascending (the readings are summed sensor by sensor, each the nearest hit), and
  /// must hold every robot within reach_sq_m2() of `robot`. `heading_dirs` (of every robot)
  /// place the grippers.
  Vec2 collision_vector(std::uint32_t robot, std::span<const Vec2> positions,
                        std::span<const Vec2> heading_dirs, std::span<const std::uint32_t> others,
                        const ProximityNoise* noise = nullptr) const;

  /// Squared centre distance beyond which another robot cannot be sensed.
  double reach_sq_m2() const { return reach_sq_m2_; }

  static constexpr int kSensors = 24;
  static constexpr int kWindowBuckets = 64;
  static constexpr int kOverlapBuckets = 32;

 private:
  /// A robot's pose for casting its rays: robot frame -> world frame.
  struct RayFrame {
    Vec2 position;
    Vec2 heading_dir;  ///< (cos, sin) of the heading
    Vec2 to_world(Vec2 v) const {
      return {position.x + (heading_dir.x * v.x - heading_dir.y * v.y),
              position.y + (heading_dir.y * v.x + heading_dir.x * v.y)};
    }
  };
  /// Nearest hit per sensor of the rays in [first, first + count) against a disc (world
  /// frame) of radius `disc_m`.
  void cast(int first, int count, const RayFrame& frame, Vec2 disc_centre, double disc_m,
            std::array<double, kSensors>& nearest_m, std::uint32_t& seen) const;
  /// The gripper of another robot: rays within its (small) bearing window.
  void cast_nose(const RayFrame& frame, Vec2 nose_world, Vec2 nose_robot_frame,
                 std::array<double, kSensors>& nearest_m, std::uint32_t& seen) const;

  struct SensorRay {
    Vec2 start;  ///< on the body, robot frame
    Vec2 tip;    ///< start + range along the sensor direction, rounded once
  };
  std::array<SensorRay, kSensors> rays_;

  double radius_m_;
  double range_m_;
  double nose_radius_m_;
  bool inside_saturated_;
  double contact_sq_m2_;     ///< (2 radius)^2: closer bodies overlap
  double reach_sq_m2_;       ///< (2 radius + nose + range)^2: farther robots are out of range
  double body_reach_sq_m2_;  ///< (2 radius + range)^2: farther bodies are out of range
  double nose_reach_sq_m2_;  ///< (radius + range + nose)^2, from this robot's centre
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
