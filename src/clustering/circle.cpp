#include "clustering/circle.h"

#include <algorithm>
#include <cmath>

#include "core/angle.h"

namespace sf {

double circle_area(double radius_m) { return kPi * radius_m * radius_m; }

bool circles_overlap(const Circle& a, const Circle& b) {
  const double reach = a.radius_m + b.radius_m;
  return distance_sq(a.center, b.center) < reach * reach;
}

double intersection_area(const Circle& a, const Circle& b) {
  // Larger circle first, so the result is bitwise symmetric in its arguments.
  const double r1 = std::max(a.radius_m, b.radius_m);
  const double r2 = std::min(a.radius_m, b.radius_m);
  const double d = distance(a.center, b.center);
  if (d >= r1 + r2) return 0.0;
  if (d <= r1 - r2) return circle_area(r2);
  // Lens: the two circular segments cut off by the common chord.
  const double cos1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
  const double cos2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
  const double kite = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  const double area =
      r1 * r1 * std::acos(cos1) + r2 * r2 * std::acos(cos2) - 0.5 * std::sqrt(std::max(0.0, kite));
  return std::clamp(area, 0.0, circle_area(r2));
}

double union_area(const Circle& a, const Circle& b) {
  return circle_area(a.radius_m) + circle_area(b.radius_m) - intersection_area(a, b);
}

double pairwise_union_area(std::span<const Circle> circles) {
  double area = 0.0;
  for (std::size_t i = 0; i < circles.size(); ++i) {
    area += circle_area(circles[i].radius_m);
    for (std::size_t j = i + 1; j < circles.size(); ++j) {
      area -= intersection_area(circles[i], circles[j]);
    }
  }
  return area;
}

double enclosing_radius(Vec2 center, const Circle& a, const Circle& b) {
  return std::max(distance(center, a.center) + a.radius_m, distance(center, b.center) + b.radius_m);
}

Circle smallest_enclosing_circle(const Circle& a, const Circle& b) {
  const double d = distance(a.center, b.center);
  if (d + b.radius_m <= a.radius_m) return a;
  if (d + a.radius_m <= b.radius_m) return b;
  const double radius = 0.5 * (d + a.radius_m + b.radius_m);
  // Centre on the segment a->b, `radius - r_a` from a's centre (d > 0 here).
  const Vec2 center = a.center + (b.center - a.center) * ((radius - a.radius_m) / d);
  return {center, radius};
}

}  // namespace sf
