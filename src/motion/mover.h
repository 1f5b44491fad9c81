#pragma once
// CPFA-ARGoS's low-level mover (BaseController), reproduced tick for tick: open-loop
// turn-then-drive primitives timed by tick counting and re-planned after each one, plus
// the foot-bot collision-avoidance manoeuvre. One MoverState per robot; free functions so
// the hot loop stays on plain data. See docs/fidelity.md "Motion model".
#include <array>
#include <cmath>
#include <cstdint>

#include "core/rng.h"
#include "core/vec2.h"
#include "motion/motion_params.h"

namespace sf {

enum class Primitive : std::uint8_t { kStop, kForward, kTurnLeft, kTurnRight };

struct PlannedPrimitive {
  Primitive kind = Primitive::kStop;
  std::int32_t ticks = 0;
};

struct WheelCommand {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

struct MoverState {
  Vec2 target;
  bool heading_to_nest = true;  ///< selects the nest tolerance pair; disables destination noise
  Primitive current = Primitive::kStop;
  std::int32_t ticks_left = 0;  ///< ticks of `current` still to run before its expiry tick
  bool pending_pop = false;     ///< a planned primitive waits to be popped next tick
  PlannedPrimitive queue[2];    ///< LIFO stack, as the reference's movement stack
  std::int32_t queue_size = 0;
  /// Whose wheel speeds this tick produced, applied next tick (MoverConstants::speeds): a
  /// primitive's, kept for its coast tick, or kStop for standing still.
  Primitive wheels = Primitive::kStop;
  std::int64_t collisions = 0;  ///< avoidance manoeuvres started
};

/// Constants derived once per run from MotionParams and the tick rate.
struct MoverConstants {
  double ticks_per_second = 16.0;
  double forward_speed_mps = 0.16;
  double rotation_speed_mps = 0.08;
  double forward_speed_cm_per_s = 16.0;  ///< RobotForwardSpeed as BaseController has it
  double rotation_speed_cm_per_s = 8.0;  ///< RobotRotationSpeed
  double turn_cm_per_deg = 0.105;
  double cos_avoid_half_cone_margin = 0.0;  ///< cos(cone + 0.01 deg): the cheap cone test
  double avoid_half_cone_deg = 37.5;
  double avoidance_step_m = 0.08;
  double forage_half_m = 0.0;
  /// noise.drive_error_sigma / turn_error_sigma: a primitive started with an error stream
  /// runs round(N (1 + e)) ticks, e ~ N(0, sigma), instead of the N it was planned for.
  double drive_error_sigma = 0.0;
  double turn_error_sigma = 0.0;
  std::array<WheelCommand, 4> speeds;  ///< wheel speeds of each Primitive, by its value
  const MotionParams* params = nullptr;
};
MoverConstants make_mover_constants(const MotionParams& params, double ticks_per_second,
                                    double forage_half_m);

// Every function below that may start a primitive takes the robot's motion-error stream
// (`error_rng`, StreamPurpose::kMotionError): null when noise.drive_error_sigma and
// turn_error_sigma are 0, and then nothing is drawn.

/// SetTarget: stores the target; a target outside the forage square is replaced by the robot's
/// position and an immediate 37.5 deg right turn (the reference's only wall behaviour).
void mover_set_target(MoverState& m, const MoverConstants& c, Vec2 target, bool heading_to_nest,
                      Vec2 position, Rng& noise_rng, Rng* error_rng = nullptr);
/// True when mover_set_target would change nothing: the same nest-bound target again (as
/// CPFA's RETURNING state sets every tick), inside the forage square, so without noise.
inline bool mover_target_unchanged(const MoverState& m, const MoverConstants& c, Vec2 target,
                                   bool heading_to_nest) {
  return heading_to_nest & m.heading_to_nest & (target == m.target) &
         (std::abs(target.x) <= c.forage_half_m) & (std::abs(target.y) <= c.forage_half_m);
}
/// Stop(): cancels the running primitive and the queue.
void mover_stop(MoverState& m);

// The phases of a tick without an obstacle, for callers that sort robots by phase (so that
// each phase runs as a batch, without unpredictable branches). mover_step_general composes them.
/// The running primitive's expiry tick (current != kStop, no ticks left).
void mover_expire(MoverState& m, const MoverConstants& c);
/// Stopped and nothing queued: SetNextMovement's plan (and the pop too, with fewer than two
/// idle ticks between primitives).
void mover_plan(MoverState& m, const MoverConstants& c, Vec2 position, double heading_rad,
                Rng* error_rng = nullptr);
/// Stopped with a planned primitive waiting: pops and starts it.
void mover_pop(MoverState& m, const MoverConstants& c, Rng* error_rng = nullptr);
/// Which of mover_plan / mover_pop a stopped mover needs.
inline bool mover_needs_plan(const MoverState& m) { return !m.pending_pop & (m.queue_size == 0); }

/// mover_step for every tick but the common one (handled inline below).
void mover_step_general(MoverState& m, const MoverConstants& c, Vec2 position, double heading_rad,
                        Vec2 obstacle_vector, Rng* error_rng = nullptr);
/// One tick of Move(): collision avoidance from the proximity vector (robot frame), then the
/// running primitive or the planner. Writes m.wheels.
inline void mover_step(MoverState& m, const MoverConstants& c, Vec2 position, double heading_rad,
                       Vec2 obstacle_vector, Rng* error_rng = nullptr) {
  // Most ticks: nothing in sight and a primitive still running.
  if (obstacle_vector.x == 0.0 && obstacle_vector.y == 0.0 && m.current != Primitive::kStop &&
      m.ticks_left > 0) {
    --m.ticks_left;
    m.wheels = m.current;
    return;
  }
  mover_step_general(m, c, position, heading_rad, obstacle_vector, error_rng);
}

/// The wheel speeds the mover produced this tick.
inline WheelCommand mover_wheels(const MoverState& m, const MoverConstants& c) {
  return c.speeds[static_cast<int>(m.wheels)];
}

/// Ticks a primitive runs for, before its expiry tick (reference rounding).
std::int32_t forward_ticks(const MoverConstants& c, double distance_m);
std::int32_t turn_ticks(const MoverConstants& c, double angle_deg);
bool mover_is_idle(const MoverState& m);

}  // namespace sf
