#include "motion/physics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "core/angle.h"
#include "world/world_params.h"

namespace sf {

namespace {

constexpr int kSensors = ProximityRing::kSensors;
constexpr double kSensorSpacing_deg = 360.0 / kSensors;
constexpr double kSensorsPerRad = kSensors / kTwoPi;
// The foot-bot IR model: reading 1 up to kSaturation_m, then scale / (d + offset).
constexpr double kSaturation_m = 0.009889556;  // ARGoS footbot_proximity_default_sensor.cpp
constexpr double kReadingScale = 0.0100527;
constexpr double kReadingOffset_m = 0.000163144;
// Slack added to every tabulated window: the bearing approximation's error (0.25 deg) and more.
constexpr double kWindowMargin_deg = 0.5;

/// atan2 within 0.004 rad (0.25 deg): enough to pick the sensor window, which has degrees of
/// slack, at a fraction of libm's cost. Pure arithmetic, so deterministic.
double approximate_atan2(double y, double x) {
  // Arithmetic on 0/1 flags rather than selects, which GCC compiles to branches (and the
  // octant of a neighbour is unpredictable).
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  const double r = small / std::max(big, 1e-300);  // in [0, 1]; 0 for the origin
  double a = r * (kPi / 4.0 + 0.273 * (1.0 - r));
  a += static_cast<double>(ay > ax) * (kPi / 2.0 - 2.0 * a);
  a += static_cast<double>(x < 0.0) * (kPi - 2.0 * a);
  return a * (1.0 - 2.0 * static_cast<double>(y < 0.0));
}

/// Unit vectors of the sensors in the robot frame (x = forward), computed as ARGoS computes
/// its readings' angles (ci_footbot_proximity_sensor.cpp: spacing pi/12, the first at half a
/// spacing, signed-normalised) and their vectors (CVector2(length, angle) = cos, sin times
/// the length). The rounding matters: the avoidance cone's edges, +-37.5 deg, fall exactly on
/// two sensors, so whether an obstacle seen by one of them alone is "in front" is decided by
/// the last bit of its angle (mover.cpp, avoid_collision).
const std::array<Vec2, kSensors>& sensor_directions() {
  static const std::array<Vec2, kSensors> directions = [] {
    std::array<Vec2, kSensors> d;
    const double spacing = kPi / 12.0;
    const double start = spacing * 0.5;
    for (int k = 0; k < kSensors; ++k) {
      double angle = start + static_cast<double>(k) * spacing;
      while (angle > kPi) angle -= kPi - (-kPi);
      d[k] = {std::cos(angle), std::sin(angle)};
    }
    return d;
  }();
  return directions;
}

/// Widest angle between a sensor's radial ray and the bearing of a body of radius R whose
/// centre is D >= 2R away at which the ray still meets the body within `range`. The ray runs
/// from R to L = R + range from the robot centre. If the tangent point (at sqrt(D^2 - R^2))
/// lies within L the limit is tangency, asin(R / D); beyond, it is where the ray's end touches
/// the body (law of cosines). Zero when the body is out of reach.
double max_hit_angle_rad(double distance_m, double radius_m, double range_m) {
  const double reach_m = radius_m + range_m;
  const double d = distance_m;
  if (d >= reach_m + radius_m) return 0.0;
  if (d * d - radius_m * radius_m <= reach_m * reach_m)
    return std::asin(std::min(1.0, radius_m / d));
  const double cos_limit = (reach_m * reach_m + d * d - radius_m * radius_m) / (2.0 * reach_m * d);
  return std::acos(std::clamp(cos_limit, -1.0, 1.0));
}

/// Widest angle between a sensor's ray and the bearing of a body of radius R whose centre is
/// 0 < D < 2R away (overlapping, transient) at which the ray can meet it, an upper bound. A
/// ray meets it either because its sensor sits inside the body (|R u - C| <= R, i.e.
/// cos(angle) >= D / 2R) or because the body lies ahead of the sensor (D cos(angle) > R) and
/// the ray's line passes within R of its centre (D sin(angle) <= R).
double overlap_hit_angle_rad(double distance_m, double radius_m) {
  const double d = distance_m;
  const double sensor_inside = std::acos(std::min(1.0, d / (2.0 * radius_m)));
  if (d <= radius_m) return sensor_inside;
  const double ahead_and_crossed = std::min(std::acos(radius_m / d), std::asin(radius_m / d));
  return std::max(sensor_inside, ahead_and_crossed);
}

/// floor(x) for x > -64, by truncation (no libm call on baseline x86-64).
int floor_small(double x) { return static_cast<int>(x + 64.0) - 64; }

/// chipmunk's circle segment query (cpShape.c circleSegmentQuery) of the segment a -> b
/// against a circle: the parameter t in [0, 1] of the first crossing, or -1. A segment that
/// starts inside the circle has its smaller root below 0 and misses it.
double segment_circle_t(Vec2 a, Vec2 b, Vec2 centre, double radius) {
  a -= centre;
  b -= centre;
  const double qa = a.dot(a) - 2.0 * a.dot(b) + b.dot(b);
  const double qb = -2.0 * a.dot(a) + 2.0 * a.dot(b);
  const double qc = a.dot(a) - radius * radius;
  const double det = qb * qb - 4.0 * qa * qc;
  if (det < 0.0) return -1.0;
  const double t = (-qb - std::sqrt(det)) / (2.0 * qa);
  return (0.0 <= t && t <= 1.0) ? t : -1.0;
}

}  // namespace

double proximity_reading(double distance_m) {
  if (distance_m < kSaturation_m) return 1.0;
  return std::min(1.0, kReadingScale / (distance_m + kReadingOffset_m));  // ARGoS truncates to 1
}

TickMotion tick_motion(WheelCommand wheels, double dt_s, double wheel_base_m) {
  const double v = 0.5 * (wheels.left_mps + wheels.right_mps);
  const double step = (wheels.right_mps - wheels.left_mps) * (dt_s / wheel_base_m);
  if (v != 0.0 && step != 0.0)
    throw std::invalid_argument("tick_motion: wheel speeds that both drive and turn");
  TickMotion m;
  m.advance_m = v * dt_s;
  m.heading_step_rad = step;
  if (step != 0.0) {
    m.cos_step = std::cos(std::abs(step));
    m.sin_step = std::copysign(std::sin(std::abs(step)), step);
  }
  return m;
}

namespace {

TickMotion motion_of(double advance_m, double turn_rad) {
  TickMotion m;
  m.advance_m = advance_m;
  m.heading_step_rad = turn_rad;
  if (turn_rad != 0.0) {
    m.cos_step = std::cos(std::abs(turn_rad));
    m.sin_step = std::copysign(std::sin(std::abs(turn_rad)), turn_rad);
  }
  return m;
}

/// One tick of chipmunk sub-steps from the converged velocities of `previous` to `current`.
TickMotion dynamics2d_tick(WheelCommand previous, WheelCommand current, double dt_s,
                           double wheel_base_m, const MotionParams& p) {
  const auto linear = [](WheelCommand w) { return 0.5 * (w.left_mps + w.right_mps); };
  const auto angular = [&](WheelCommand w) { return (w.right_mps - w.left_mps) / wheel_base_m; };
  const double h = dt_s / static_cast<double>(p.physics_substeps);
  const double max_dv = p.drive_max_force_n * h / p.robot_mass_kg;
  double v = linear(previous), w = angular(previous);
  const double v_target = linear(current), w_target = angular(current);
  double advance = 0.0, turn = 0.0;
  for (std::int64_t k = 0; k < p.physics_substeps; ++k) {
    advance += v * h;  // positions first, with the velocity of the last solve
    turn += w * h;
    v += std::clamp(v_target - v, -max_dv, max_dv);
    w = w_target;
  }
  if (v != v_target)
    throw std::invalid_argument(
        "motion.drive_max_force_n: too small for the robot to reach its speed within a tick");
  return motion_of(advance, turn);
}

}  // namespace

TickMotionTable make_tick_motion_table(const MoverConstants& mover, double dt_s,
                                       double wheel_base_m) {
  TickMotionTable table;
  const MotionParams& p = *mover.params;
  for (std::size_t previous = 0; previous < 4; ++previous)
    for (std::size_t current = 0; current < 4; ++current) {
      const WheelCommand now = mover.speeds[current];
      table[4 * previous + current] =
          p.drive_model == DriveModel::kIdeal
              ? tick_motion(now, dt_s, wheel_base_m)
              : dynamics2d_tick(mover.speeds[previous], now, dt_s, wheel_base_m, p);
    }
  return table;
}

std::optional<std::string> drive_model_problem(const MotionParams& params,
                                               std::int64_t ticks_per_second) {
  if (params.drive_model != DriveModel::kDynamics2d) return std::nullopt;
  const auto tps = static_cast<double>(ticks_per_second);
  try {
    // The very table a run builds, so the check and the run cannot disagree.
    make_tick_motion_table(make_mover_constants(params, tps, 0.0), 1.0 / tps, kWheelBase_m);
  } catch (const std::invalid_argument&) {
    const double speed_mps = std::max(params.forward_speed_mps, params.rotation_speed_mps);
    return fmt::format(
        "keys 'motion.drive_max_force_n' / 'run.ticks_per_second': with motion.drive_model = "
        "dynamics2d a drive of {} N on {} kg cannot reach {} m/s within one tick of {} s; "
        "expected at most {} ticks per second (even), a larger force, or motion.drive_model = "
        "ideal",
        params.drive_max_force_n, params.robot_mass_kg, speed_mps, 1.0 / tps,
        2.0 * std::floor(params.drive_max_force_n / (2.0 * params.robot_mass_kg * speed_mps)));
  }
  return std::nullopt;
}

void integrate_primitives(std::span<Vec2> positions, std::span<double> headings_rad,
                          std::span<Vec2> heading_dirs, std::span<const MoverState> movers,
                          std::span<Primitive> applied, const TickMotionTable& motions) {
  for (size_t i = 0; i < positions.size(); ++i) {
    // No branch on drive or turn (robots interleave them unpredictably): a drive's rotation is
    // the identity and a turn's advance is 0, both exactly. A turn rotates the cached heading
    // vector rather than recompute it from the angle; the two stay within ~1e-13 rad over a
    // run (rounding only), far below any tolerance.
    const Primitive now = movers[i].wheels;
    const TickMotion& m = motions[tick_motion_index(applied[i], now)];
    applied[i] = now;
    const Vec2 dir = heading_dirs[i];
    positions[i] += dir * m.advance_m;
    headings_rad[i] = wrap_pi_near(headings_rad[i] + m.heading_step_rad);
    heading_dirs[i] = {m.cos_step * dir.x - m.sin_step * dir.y,
                       m.sin_step * dir.x + m.cos_step * dir.y};
  }
}

namespace {

/// The fraction of a wheel's travel left after this tick's slip.
double slip_kept(Rng& rng, double sigma) {
  return 1.0 - std::min(1.0, std::abs(rng.normal01() * sigma));
}

}  // namespace

void integrate_primitives_with_slip(std::span<Vec2> positions, std::span<double> headings_rad,
                                    std::span<Vec2> heading_dirs,
                                    std::span<const MoverState> movers,
                                    std::span<Primitive> applied, const TickMotionTable& motions,
                                    double wheel_base_m, double slip_sigma,
                                    std::span<Rng> slip_rngs) {
  const double half_base_m = 0.5 * wheel_base_m;
  for (size_t i = 0; i < positions.size(); ++i) {
    const Primitive now = movers[i].wheels;
    const TickMotion& m = motions[tick_motion_index(applied[i], now)];
    applied[i] = now;
    if (m.advance_m == 0.0 && m.heading_step_rad == 0.0) continue;  // at rest: nothing slips
    Rng& rng = slip_rngs[i];
    const double left_m =
        (m.advance_m - half_base_m * m.heading_step_rad) * slip_kept(rng, slip_sigma);
    const double right_m =
        (m.advance_m + half_base_m * m.heading_step_rad) * slip_kept(rng, slip_sigma);
    const double advance_m = 0.5 * (left_m + right_m);
    const double turn_rad = (right_m - left_m) / wheel_base_m;
    const Vec2 dir = heading_dirs[i];
    const Vec2 mid = Vec2::from_polar(1.0, headings_rad[i] + 0.5 * turn_rad);
    positions[i] += mid * advance_m;
    headings_rad[i] = wrap_pi_near(headings_rad[i] + turn_rad);
    const double c = std::cos(turn_rad), s = std::sin(turn_rad);
    heading_dirs[i] = {c * dir.x - s * dir.y, s * dir.x + c * dir.y};
  }
}

double ProximityNoise::apply(double reading) const {
  if (miss_probability > 0.0 && rng->uniform01() < miss_probability) return 0.0;
  if (sigma > 0.0) reading = std::clamp(reading + rng->normal01() * sigma, 0.0, 1.0);
  return reading;
}

void keep_inside_arena(std::span<Vec2> positions, double radius_m, double arena_half_m) {
  const double limit = arena_half_m - radius_m;
  for (auto& p : positions) {
    p.x = std::clamp(p.x, -limit, limit);
    p.y = std::clamp(p.y, -limit, limit);
  }
}

void resolve_contacts(std::span<Vec2> positions, double radius_m, double arena_half_m,
                      const NeighbourList& near, int iterations) {
  const double min_distance = 2.0 * radius_m;
  const double min_distance_sq = min_distance * min_distance;
  for (int it = 0; it < iterations; ++it) {
    bool moved = false;
    for (const auto& [i, j] : near.pairs()) {
      const Vec2 delta = positions[j] - positions[i];
      const double d_sq = delta.norm_sq();
      if (d_sq >= min_distance_sq) continue;
      const double d = std::sqrt(d_sq);
      // Coincident centres: separate along x, lower id to the left (deterministic).
      const Vec2 normal = d > 1e-12 ? delta / d : Vec2{1.0, 0.0};
      const Vec2 push = normal * (0.5 * (min_distance - d));
      positions[i] -= push;
      positions[j] += push;
      moved = true;
    }
    keep_inside_arena(positions, radius_m, arena_half_m);
    if (!moved) break;
  }
}

ProximityRing::ProximityRing(double radius_m, double range_m, double nose_radius_m,
                             InsideBody inside)
    : radius_m_(radius_m),
      range_m_(range_m),
      nose_radius_m_(nose_radius_m),
      inside_saturated_(inside == InsideBody::kSaturated),
      contact_sq_m2_(4.0 * radius_m * radius_m),
      reach_sq_m2_((2.0 * radius_m + nose_radius_m + range_m) *
                   (2.0 * radius_m + nose_radius_m + range_m)),
      body_reach_sq_m2_((2.0 * radius_m + range_m) * (2.0 * radius_m + range_m)),
      nose_reach_sq_m2_((radius_m + range_m + nose_radius_m) *
                        (radius_m + range_m + nose_radius_m)) {
  const auto& directions = sensor_directions();
  for (int k = 0; k < kSensors; ++k) {
    const Vec2 start = directions[k] * radius_m;
    rays_[k] = {start, start + directions[k] * range_m};
  }
  const auto in_sensor_spacings = [](double half_rad) {
    return (rad_to_deg(half_rad) + kWindowMargin_deg) / kSensorSpacing_deg;
  };
  buckets_per_m2_ = kWindowBuckets / (body_reach_sq_m2_ - contact_sq_m2_);
  for (int b = 0; b < kWindowBuckets; ++b) {
    // The window narrows with distance, so a bucket's nearest edge bounds the whole bucket.
    const double nearest_m = std::sqrt(contact_sq_m2_ + b / buckets_per_m2_);
    half_window_sensors_[b] = in_sensor_spacings(max_hit_angle_rad(nearest_m, radius_m, range_m));
  }
  // Overlapping bodies: the bound is decreasing from the sensor-inside term and rises, then
  // falls (peak at D = sqrt(2) R) from the other, so a bucket's maximum is at an edge or there.
  overlap_buckets_per_m2_ = kOverlapBuckets / contact_sq_m2_;
  for (int b = 0; b < kOverlapBuckets; ++b) {
    const double near_m = std::sqrt(b / overlap_buckets_per_m2_);
    const double far_m = std::sqrt((b + 1) / overlap_buckets_per_m2_);
    const double peak_m = std::clamp(std::sqrt(2.0) * radius_m, near_m, far_m);
    double half_rad = kPi;  // coincident centres: every sensor may be inside the other body
    if (near_m > 0.0)
      half_rad =
          std::max({overlap_hit_angle_rad(near_m, radius_m), overlap_hit_angle_rad(far_m, radius_m),
                    overlap_hit_angle_rad(peak_m, radius_m)});
    overlap_half_window_sensors_[b] = in_sensor_spacings(half_rad);
  }
}

double ProximityRing::half_window_sensors(double centre_norm_sq) const {
  if (centre_norm_sq >= contact_sq_m2_) [[likely]] {
    const int bucket = std::min(
        kWindowBuckets - 1, static_cast<int>((centre_norm_sq - contact_sq_m2_) * buckets_per_m2_));
    return half_window_sensors_[bucket];
  }
  const int bucket =
      std::min(kOverlapBuckets - 1, static_cast<int>(centre_norm_sq * overlap_buckets_per_m2_));
  return overlap_half_window_sensors_[bucket];
}

void ProximityRing::cast(int first, int count, const RayFrame& frame, Vec2 disc_centre,
                         double disc_m, std::array<double, kSensors>& nearest_m,
                         std::uint32_t& seen) const {
  for (int n = 0, k = first; n < count; ++n, k = k + 1 == kSensors ? 0 : k + 1) {
    // The ray in the world frame, as ARGoS's proximity sensor casts it: the robot frame's
    // start and tip rotated by the heading and moved to the robot (exact for heading 0, which
    // is what keeps the paper grid's start ties as ARGoS breaks them).
    const Vec2 start = frame.to_world(rays_[k].start), end = frame.to_world(rays_[k].tip);
    const Vec2 centre_from_start = disc_centre - start;
    if (centre_from_start.norm_sq() < disc_m * disc_m) {  // the sensor is inside the disc
      if (inside_saturated_) {
        nearest_m[k] = 0.0;
        seen |= 1u << k;
      }
      continue;
    }
    const double t = segment_circle_t(start, end, disc_centre, disc_m);
    // ARGoS keeps an intersection only if strictly before the ray's end, and reads the
    // distance as t times the ray's length.
    if (t < 0.0 || t >= 1.0) continue;
    const double d = t * (end - start).norm();
    const std::uint32_t bit = 1u << k;
    nearest_m[k] = (seen & bit) ? std::min(nearest_m[k], d) : d;
    seen |= bit;
  }
}

void ProximityRing::cast_nose(const RayFrame& frame, Vec2 nose_world, Vec2 nose_robot_frame,
                              std::array<double, kSensors>& nearest_m, std::uint32_t& seen) const {
  const double nose_sq = nose_robot_frame.norm_sq();
  if (nose_sq > nose_reach_sq_m2_) return;
  // A radial ray at angle phi from the nose's bearing passes nose_distance * sin(phi) from
  // its centre, so only |phi| <= asin(nose / distance) can hit (all rays if it covers us).
  int first = 0, count = kSensors;
  const double ratio = nose_radius_m_ * nose_radius_m_ / std::max(nose_sq, 1e-300);
  if (ratio < 1.0) {
    const double half =
        (rad_to_deg(std::asin(std::sqrt(ratio))) + kWindowMargin_deg) / kSensorSpacing_deg;
    const double at =
        approximate_atan2(nose_robot_frame.y, nose_robot_frame.x) * kSensorsPerRad - 0.5;
    first = -floor_small(half - at);
    count = floor_small(at + half) - first + 1;
    first += kSensors * (first < 0);
  }
  cast(first, count, frame, nose_world, nose_radius_m_, nearest_m, seen);
}

Vec2 ProximityRing::collision_vector(std::uint32_t robot, std::span<const Vec2> positions,
                                     std::span<const Vec2> heading_dirs,
                                     std::span<const std::uint32_t> others,
                                     const ProximityNoise* noise) const {
  const Vec2 self = positions[robot];
  const Vec2 heading_dir = heading_dirs[robot];
  const double c = heading_dir.x, s = heading_dir.y;
  const auto& directions = sensor_directions();
  const RayFrame frame{self, heading_dir};
  // Per sensor the nearest hit: the reading falls with distance (exactly, in floating point
  // too), so the max reading over bodies is the reading of the nearest, and the division is
  // left out of the ray loop. Valid where `seen` has the bit.
  std::array<double, kSensors> nearest_m;
  std::uint32_t seen = 0;
  const auto to_robot_frame = [&](Vec2 v) { return Vec2{c * v.x + s * v.y, -s * v.x + c * v.y}; };
  for (const std::uint32_t j : others) {
    const Vec2 delta = positions[j] - self;
    const double centre_norm_sq = delta.norm_sq();
    if (centre_norm_sq > reach_sq_m2_) continue;
    // Work in the robot frame, where the sensor origins and directions are constants.
    const Vec2 centre = to_robot_frame(delta);
    if (nose_radius_m_ > 0.0) {
      // chipmunk places the gripper disc at the body's position plus the rotated (R, 0).
      const Vec2 nose =
          positions[j] + Vec2{radius_m_ * heading_dirs[j].x - 0.0 * heading_dirs[j].y,
                              radius_m_ * heading_dirs[j].y + 0.0 * heading_dirs[j].x};
      cast_nose(frame, nose, to_robot_frame(nose - self), nearest_m, seen);
    }
    if (centre_norm_sq > body_reach_sq_m2_) continue;
    // Sensors k whose direction lies within the tabulated window around the bearing (a
    // window of 12 or more sensors each side is the whole ring).
    const double half = half_window_sensors(centre_norm_sq);
    int first = 0, count = kSensors;
    if (half < 0.5 * kSensors - 0.5) [[likely]] {
      const double at =
          approximate_atan2(centre.y, centre.x) * kSensorsPerRad - 0.5;  // sensor units
      first = -floor_small(half - at);                                   // ceil(at - half)
      count = floor_small(at + half) - first + 1;
      first += kSensors * (first < 0);
    }
    cast(first, count, frame, positions[j], radius_m_, nearest_m, seen);
  }
  if (seen == 0) return {};
  Vec2 sum;
  if (noise) {
    for (; seen != 0; seen &= seen - 1) {
      const int k = std::countr_zero(seen);
      sum += directions[k] * noise->apply(proximity_reading(nearest_m[k]));
    }
    return sum / static_cast<double>(kSensors);
  }
  for (; seen != 0; seen &= seen - 1) {  // the sensors that saw something, ascending
    const int k = std::countr_zero(seen);
    sum += directions[k] * proximity_reading(nearest_m[k]);
  }
  return sum / static_cast<double>(kSensors);
}

}  // namespace sf
