#include "motion/mover.h"

#include <algorithm>
#include <cmath>

#include "core/angle.h"

namespace sf {

namespace {

void push(MoverState& m, PlannedPrimitive p) {
  if (m.queue_size < 2) m.queue[m.queue_size++] = p;
}

/// The ticks a primitive planned for p.ticks runs with a multiplicative duration error (at
/// least one: a planned primitive still moves). One draw, only if its kind's sigma is set.
std::int32_t ticks_with_error(const MoverConstants& c, PlannedPrimitive p, Rng& error_rng) {
  const double sigma = p.kind == Primitive::kForward ? c.drive_error_sigma : c.turn_error_sigma;
  if (sigma <= 0.0 || p.ticks <= 0) return p.ticks;
  const double ticks =
      std::round(static_cast<double>(p.ticks) * (1.0 + error_rng.normal01() * sigma));
  return static_cast<std::int32_t>(std::max(1.0, ticks));
}

void start(MoverState& m, const MoverConstants& c, PlannedPrimitive p, Rng* error_rng) {
  m.current = p.kind;
  m.ticks_left = error_rng ? ticks_with_error(c, p, *error_rng) : p.ticks;
}

PlannedPrimitive turn_by(const MoverConstants& c, double angle_deg, bool left) {
  return {left ? Primitive::kTurnLeft : Primitive::kTurnRight, turn_ticks(c, angle_deg)};
}

/// SetNextMovement: one turn, one straight drive, or nothing when the target is reached.
PlannedPrimitive plan(const MoverState& m, const MoverConstants& c, Vec2 position,
                      double heading_rad) {
  const MotionParams& p = *c.params;
  const double distance_tolerance =
      m.heading_to_nest ? p.nest_distance_tolerance_m : p.target_distance_tolerance_m;
  const double angle_tolerance =
      m.heading_to_nest ? p.nest_angle_tolerance_rad : p.target_angle_tolerance_rad;
  const Vec2 to_target = m.target - position;
  const double distance = to_target.norm();
  if (distance <= distance_tolerance) return {Primitive::kStop, 0};
  // As BaseController: (heading - bearing) signed-normalised by whole turns, in degrees by
  // CRadians::RADIANS_TO_DEGREES; a positive error is a target to the right.
  double error = heading_rad - to_target.angle();
  while (error > kPi) error -= kPi - (-kPi);
  while (error < -kPi) error += kPi - (-kPi);
  if (std::abs(error) > angle_tolerance)
    return turn_by(c, std::abs(error) * kRadiansToDegrees, error < 0.0);
  return {Primitive::kForward, forward_ticks(c, distance)};
}

/// CollisionDetection: an obstacle inside the front cone starts an avoidance turn away from it
/// and queues a short forward step. Returns true if it fired. The cone test is ARGoS's, to the
/// last bit: the vector's angle in degrees (atan2 times CRadians::RADIANS_TO_DEGREES) within
/// [-cone, +cone], both ends included. A single reading on a cone-edge sensor lands on the
/// edge up to rounding, which ARGoS decides one way for +37.5 deg and the other for -37.5 deg.
bool avoid_collision(MoverState& m, const MoverConstants& c, Vec2 obstacle_vector, Rng* error_rng) {
  if (obstacle_vector.x == 0.0 && obstacle_vector.y == 0.0) return false;
  // Cheap test first (most obstacles are beside or behind); it admits the cone with a margin
  // and the exact angle decides.
  if (c.avoid_half_cone_deg < 89.0 &&
      !(obstacle_vector.x > 0.0 &&
        obstacle_vector.norm() * c.cos_avoid_half_cone_margin <= obstacle_vector.x))
    return false;
  const double bearing_deg = obstacle_vector.angle() * kRadiansToDegrees;
  if (!(-c.avoid_half_cone_deg <= bearing_deg && bearing_deg <= c.avoid_half_cone_deg))
    return false;
  m.queue_size = 0;
  m.pending_pop = false;
  push(m, {Primitive::kForward, forward_ticks(c, c.avoidance_step_m)});
  // Obstacle on the right (bearing <= 0) -> turn left, else right.
  start(m, c, turn_by(c, c.avoid_half_cone_deg + std::abs(bearing_deg), bearing_deg <= 0.0),
        error_rng);
  ++m.collisions;
  return true;
}

}  // namespace

MoverConstants make_mover_constants(const MotionParams& params, double ticks_per_second,
                                    double forage_half_m) {
  MoverConstants c;
  c.ticks_per_second = ticks_per_second;
  c.forward_speed_mps = params.forward_speed_mps;
  c.forward_speed_cm_per_s = 100.0 * params.forward_speed_mps;
  c.rotation_speed_cm_per_s = 100.0 * params.rotation_speed_mps;
  c.rotation_speed_mps = params.rotation_speed_mps;
  c.turn_cm_per_deg = params.turn_cm_per_deg;
  c.avoid_half_cone_deg = params.avoidance_half_cone_deg;
  c.cos_avoid_half_cone_margin = std::cos(deg_to_rad(params.avoidance_half_cone_deg + 0.01));
  c.avoidance_step_m = params.avoidance_step_m;
  c.forage_half_m = forage_half_m;
  const double forward = c.forward_speed_mps, rotation = c.rotation_speed_mps;
  c.speeds[static_cast<int>(Primitive::kStop)] = {};
  c.speeds[static_cast<int>(Primitive::kForward)] = {forward, forward};
  c.speeds[static_cast<int>(Primitive::kTurnLeft)] = {-rotation, rotation};
  c.speeds[static_cast<int>(Primitive::kTurnRight)] = {rotation, -rotation};
  c.params = &params;
  return c;
}

// Both as BaseController rounds them, operation for operation (SetTargetTravelDistance,
// SetTargetAngleDistance): ceil(tps * cm / (cm/s)).
std::int32_t forward_ticks(const MoverConstants& c, double distance_m) {
  const double cm = distance_m * 100.0;
  return static_cast<std::int32_t>(std::ceil((c.ticks_per_second * cm) / c.forward_speed_cm_per_s));
}

std::int32_t turn_ticks(const MoverConstants& c, double angle_deg) {
  const double arc_cm = c.turn_cm_per_deg * angle_deg;
  return static_cast<std::int32_t>(
      std::ceil((c.ticks_per_second * arc_cm) / c.rotation_speed_cm_per_s));
}

bool mover_is_idle(const MoverState& m) {
  return m.current == Primitive::kStop && m.queue_size == 0 && !m.pending_pop;
}

void mover_set_target(MoverState& m, const MoverConstants& c, Vec2 target, bool heading_to_nest,
                      Vec2 position, Rng& noise_rng, Rng* error_rng) {
  const double noise = c.params->destination_noise_stdev;
  if (!heading_to_nest && noise > 0.0) {
    const double sigma = noise * distance(position, m.target);  // reference: previous target
    target += Vec2{noise_rng.normal(0.0, sigma), noise_rng.normal(0.0, sigma)};
  }
  m.heading_to_nest = heading_to_nest;
  if (std::abs(target.x) > c.forage_half_m || std::abs(target.y) > c.forage_half_m) {
    m.target = position;
    m.queue_size = 0;
    m.pending_pop = false;
    start(m, c, turn_by(c, c.avoid_half_cone_deg, /*left=*/false), error_rng);
    return;
  }
  m.target = target;
}

void mover_stop(MoverState& m) {
  m.current = Primitive::kStop;
  m.ticks_left = 0;
  m.queue_size = 0;
  m.pending_pop = false;
}

void mover_expire(MoverState& m, const MoverConstants& c) {
  // Stop() without a zero command, so the robot coasts one more tick.
  const bool turning = m.current != Primitive::kForward;
  if (!(turning ? c.params->coast_tick_turns : c.params->coast_tick)) m.wheels = Primitive::kStop;
  m.current = Primitive::kStop;
}

void mover_plan(MoverState& m, const MoverConstants& c, Vec2 position, double heading_rad,
                Rng* error_rng) {
  m.wheels = Primitive::kStop;
  push(m, plan(m, c, position, heading_rad));
  m.pending_pop = true;
  if (c.params->idle_ticks_between_primitives < 2)
    mover_pop(m, c, error_rng);  // plan and pop in one tick
}

void mover_pop(MoverState& m, const MoverConstants& c, Rng* error_rng) {
  m.wheels = Primitive::kStop;
  if (m.queue_size == 0) {  // only reachable via a cleared queue
    m.pending_pop = false;
    return;
  }
  const PlannedPrimitive next = m.queue[--m.queue_size];
  m.pending_pop = m.queue_size > 0;
  if (next.kind == Primitive::kStop || next.ticks <= 0) return;
  start(m, c, next, error_rng);
  if (c.params->idle_ticks_between_primitives >= 1) return;
  --m.ticks_left;
  m.wheels = m.current;
}

void mover_step_general(MoverState& m, const MoverConstants& c, Vec2 position, double heading_rad,
                        Vec2 obstacle_vector, Rng* error_rng) {
  if (avoid_collision(m, c, obstacle_vector, error_rng)) {
    m.ticks_left--;  // the turn runs from this tick on
    m.wheels = m.current;
    return;
  }
  if (m.current != Primitive::kStop) {
    if (m.ticks_left > 0) {
      --m.ticks_left;
      m.wheels = m.current;
    } else {
      mover_expire(m, c);
    }
    return;
  }
  // Stopped: plan, then pop; each takes a zero-command tick in the reference.
  if (mover_needs_plan(m))
    mover_plan(m, c, position, heading_rad, error_rng);
  else
    mover_pop(m, c, error_rng);
}

}  // namespace sf
