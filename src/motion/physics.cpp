#include "motion/physics.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "core/angle.h"

namespace sf {

namespace {

constexpr int kSensors = ProximityRing::kSensors;
constexpr double kSensorSpacing_deg = 360.0 / kSensors;
constexpr double kFirstSensor_deg = 0.5 * kSensorSpacing_deg;
constexpr double kSensorsPerRad = kSensors / kTwoPi;
// The foot-bot IR model: reading 1 up to kSaturation_m, then scale / (d + offset).
constexpr double kSaturation_m = 0.00989;
constexpr double kReadingScale = 0.0100527;
constexpr double kReadingOffset_m = 0.000163;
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

/// Unit vectors of the sensors in the robot frame (x = forward).
const std::array<Vec2, kSensors>& sensor_directions() {
  static const std::array<Vec2, kSensors> directions = [] {
    std::array<Vec2, kSensors> d;
    for (int k = 0; k < kSensors; ++k)
      d[k] = Vec2::from_polar(1.0, deg_to_rad(kFirstSensor_deg + kSensorSpacing_deg * k));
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

/// Distance from a ring sensor to a disc, or -1 if the disc is not hit within range. The
/// sensor sits at radius_m * u on the body and looks along u; `centre` is the other disc's
/// centre in the robot frame. With p = centre . u the ray-circle equation reduces to
/// t^2 + 2 (R - p) t + |centre|^2 - 2 R p = 0.
double ring_ray_distance(Vec2 u, Vec2 centre, double centre_norm_sq, double radius, double range) {
  const double p = centre.dot(u);
  const double c = centre_norm_sq - 2.0 * radius * p;
  if (c <= 0.0) return 0.0;  // sensor inside the other body (deep overlaps: whatever it faces)
  const double b = radius - p;
  if (b >= 0.0) return -1.0;  // looking away from (or tangent to) the other body
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return -1.0;
  const double t = -b - std::sqrt(discriminant);
  return t <= range ? t : -1.0;
}

}  // namespace

double proximity_reading(double distance_m) {
  if (distance_m < kSaturation_m) return 1.0;
  return kReadingScale / (distance_m + kReadingOffset_m);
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

std::array<TickMotion, 4> make_tick_motions(const MoverConstants& mover, double dt_s,
                                            double wheel_base_m) {
  std::array<TickMotion, 4> motions;
  for (size_t k = 0; k < motions.size(); ++k)
    motions[k] = tick_motion(mover.speeds[k], dt_s, wheel_base_m);
  return motions;
}

void integrate_primitives(std::span<Vec2> positions, std::span<double> headings_rad,
                          std::span<Vec2> heading_dirs, std::span<const MoverState> movers,
                          const std::array<TickMotion, 4>& motions) {
  for (size_t i = 0; i < positions.size(); ++i) {
    // No branch on drive or turn (robots interleave them unpredictably): a drive's rotation is
    // the identity and a turn's advance is 0, both exactly. A turn rotates the cached heading
    // vector rather than recompute it from the angle; the two stay within ~1e-13 rad over a
    // run (rounding only), far below any tolerance.
    const TickMotion& m = motions[static_cast<size_t>(movers[i].wheels)];
    const Vec2 dir = heading_dirs[i];
    positions[i] += dir * m.advance_m;
    headings_rad[i] = wrap_pi_near(headings_rad[i] + m.heading_step_rad);
    heading_dirs[i] = {m.cos_step * dir.x - m.sin_step * dir.y,
                       m.sin_step * dir.x + m.cos_step * dir.y};
  }
}

void resolve_contacts(std::span<Vec2> positions, double radius_m, double arena_half_m,
                      const NeighbourList& near, int iterations) {
  const double min_distance = 2.0 * radius_m;
  const double min_distance_sq = min_distance * min_distance;
  const double limit = arena_half_m - radius_m;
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
    for (auto& p : positions) {
      p.x = std::clamp(p.x, -limit, limit);
      p.y = std::clamp(p.y, -limit, limit);
    }
    if (!moved) break;
  }
}

ProximityRing::ProximityRing(double radius_m, double range_m)
    : radius_m_(radius_m),
      range_m_(range_m),
      contact_sq_m2_(4.0 * radius_m * radius_m),
      reach_sq_m2_((2.0 * radius_m + range_m) * (2.0 * radius_m + range_m)) {
  const auto in_sensor_spacings = [](double half_rad) {
    return (rad_to_deg(half_rad) + kWindowMargin_deg) / kSensorSpacing_deg;
  };
  buckets_per_m2_ = kWindowBuckets / (reach_sq_m2_ - contact_sq_m2_);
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

Vec2 ProximityRing::collision_vector(std::uint32_t robot, std::span<const Vec2> positions,
                                     Vec2 heading_dir,
                                     std::span<const std::uint32_t> others) const {
  const Vec2 self = positions[robot];
  const double c = heading_dir.x, s = heading_dir.y;
  const auto& directions = sensor_directions();
  // Per sensor the nearest hit: the reading falls with distance (exactly, in floating point
  // too), so the max reading over bodies is the reading of the nearest, and the division is
  // left out of the ray loop. Valid where `seen` has the bit.
  std::array<double, kSensors> nearest_m;
  std::uint32_t seen = 0;
  for (const std::uint32_t j : others) {
    const Vec2 delta = positions[j] - self;
    const double centre_norm_sq = delta.norm_sq();
    if (centre_norm_sq > reach_sq_m2_) continue;
    // Work in the robot frame, where the sensor origins and directions are constants.
    const Vec2 centre{c * delta.x + s * delta.y, -s * delta.x + c * delta.y};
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
    for (int n = 0, k = first; n < count; ++n, k = k + 1 == kSensors ? 0 : k + 1) {
      const double t =
          ring_ray_distance(directions[k], centre, centre_norm_sq, radius_m_, range_m_);
      if (t < 0.0) continue;
      const std::uint32_t bit = 1u << k;
      nearest_m[k] = (seen & bit) ? std::min(nearest_m[k], t) : t;
      seen |= bit;
    }
  }
  if (seen == 0) return {};
  Vec2 sum;
  for (; seen != 0; seen &= seen - 1) {  // the sensors that saw something, ascending
    const int k = std::countr_zero(seen);
    sum += directions[k] * proximity_reading(nearest_m[k]);
  }
  return sum / static_cast<double>(kSensors);
}

}  // namespace sf
