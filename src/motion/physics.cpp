#include "motion/physics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angle.h"

namespace sf {

namespace {

constexpr int kProximitySensors = 24;
constexpr int kSensorWindow = 3;  // sensors each side of the one nearest the bearing

/// atan2 within 0.004 rad (0.25 deg): enough to pick the sensor window, which has degrees of
/// slack, at a fraction of libm's cost. Pure arithmetic, so deterministic.
double approximate_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  const bool steep = ay > ax;
  const double r = steep ? ax / ay : ay / ax;  // in [0, 1]
  double a = r * (kPi / 4.0 + 0.273 * (1.0 - r));
  if (steep) a = kPi / 2.0 - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

struct SensorRing {
  std::array<Vec2, kProximitySensors> direction;  // unit vectors in the robot frame
};

const SensorRing& sensor_ring() {
  static const SensorRing ring = [] {
    SensorRing r;
    for (int k = 0; k < kProximitySensors; ++k)
      r.direction[k] = Vec2::from_polar(1.0, deg_to_rad(7.5 + 15.0 * k));
    return r;
  }();
  return ring;
}

/// Distance from a ring sensor to a disc, or -1 if the disc is not hit within range. The
/// sensor sits at radius_m * u on the body and looks along u; `centre` is the other disc's
/// centre in the robot frame. With p = centre . u the ray-circle equation reduces to
/// t^2 + 2 (R - p) t + |centre|^2 - 2 R p = 0.
double ring_ray_distance(Vec2 u, Vec2 centre, double centre_norm_sq, double radius, double range) {
  const double p = centre.dot(u);
  const double b = radius - p;
  if (b >= 0.0) return -1.0;  // looking away from (or tangent to) the other body
  const double c = centre_norm_sq - 2.0 * radius * p;
  if (c <= 0.0) return 0.0;   // sensor inside the other body
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return -1.0;
  const double t = -b - std::sqrt(discriminant);
  return t <= range ? t : -1.0;
}

}  // namespace

double proximity_reading(double distance_m) {
  if (distance_m < 0.00989) return 1.0;
  return 0.0100527 / (distance_m + 0.000163);
}

void integrate_differential_drive(std::span<Vec2> positions, std::span<double> headings_rad,
                                  std::span<Vec2> heading_dirs, std::span<const double> left_mps,
                                  std::span<const double> right_mps, double dt_s,
                                  double wheel_base_m) {
  for (size_t i = 0; i < positions.size(); ++i) {
    const double v = 0.5 * (left_mps[i] + right_mps[i]);
    const double omega = (right_mps[i] - left_mps[i]) / wheel_base_m;
    if (omega == 0.0) {
      if (v != 0.0) positions[i] += heading_dirs[i] * (v * dt_s);
      continue;
    }
    if (v != 0.0)
      positions[i] += Vec2::from_polar(v * dt_s, headings_rad[i] + 0.5 * omega * dt_s);
    headings_rad[i] = wrap_pi_near(headings_rad[i] + omega * dt_s);
    heading_dirs[i] = Vec2::from_polar(1.0, headings_rad[i]);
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

Vec2 proximity_vector(std::uint32_t robot, std::span<const Vec2> positions, Vec2 heading_dir,
                      const NeighbourList& near, double radius_m, double range_m) {
  const Vec2 self = positions[robot];
  const double reach = 2.0 * radius_m + range_m;
  std::array<double, kProximitySensors> readings;
  bool any = false;
  const double c = heading_dir.x, s = heading_dir.y;
  const auto& ring = sensor_ring();
  for (const std::uint32_t j : near.of(robot)) {
    const Vec2 delta = positions[j] - self;
    if (delta.norm_sq() > reach * reach) continue;
    if (!any) {
      any = true;
      readings.fill(0.0);
    }
    // Work in the robot frame, where the sensor origins and directions are constants.
    const Vec2 centre{c * delta.x + s * delta.y, -s * delta.x + c * delta.y};
    // Each ray is a radial half-line from the robot centre (the sensor sits on the body and
    // looks outwards), so it can hit a disc of radius R centred at distance D only within
    // asin(R / D) of the bearing: 30 deg for touching bodies (D >= 2R). The window of 7
    // sensors covers +-(30 + 7.5 for the nearest-sensor rounding + approximation) deg;
    // overlapping bodies (D < 2R, transient) get the whole ring.
    const double centre_norm_sq = centre.norm_sq();
    const bool overlapping = centre_norm_sq < 4.0 * radius_m * radius_m;
    const int window = overlapping ? kProximitySensors / 2 : kSensorWindow;
    const double bearing_deg = rad_to_deg(approximate_atan2(centre.y, centre.x));
    // Index of the sensor nearest the bearing; +13.5 keeps the argument positive so the
    // truncating cast rounds to nearest.
    const int nearest = static_cast<int>((bearing_deg - 7.5) / 15.0 + 13.5) - 13;
    for (int offset = -window; offset < window + (overlapping ? 0 : 1); ++offset) {
      int k = nearest + offset;
      if (k < 0) k += kProximitySensors;
      if (k < 0) k += kProximitySensors;
      if (k >= kProximitySensors) k -= kProximitySensors;
      const double t =
          ring_ray_distance(ring.direction[k], centre, centre_norm_sq, radius_m, range_m);
      if (t >= 0.0) readings[k] = std::max(readings[k], proximity_reading(t));
    }
  }
  if (!any) return {};
  Vec2 sum;
  for (int k = 0; k < kProximitySensors; ++k) sum += ring.direction[k] * readings[k];
  return sum / static_cast<double>(kProximitySensors);
}

}  // namespace sf
