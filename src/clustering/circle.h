#pragma once
// Circle geometry for the cluster map: exact areas of circle-circle intersections and
// unions, and the circle that encloses two circles.
#include <span>

#include "core/vec2.h"

namespace sf {

struct Circle {
  Vec2 center;
  /// Radius (m), >= 0.
  double radius_m = 0.0;
};

double circle_area(double radius_m);

/// True when p lies in the closed disc.
inline bool disc_contains(const Circle& c, Vec2 p) {
  return distance_sq(c.center, p) <= c.radius_m * c.radius_m;
}

/// True when the open discs overlap: centre distance < r1 + r2 (tangent circles do not).
bool circles_overlap(const Circle& a, const Circle& b);

/// Exact area (m^2) of the intersection of two discs: 0 when disjoint or tangent, the
/// smaller disc when one contains the other, otherwise the lens formed by two segments.
double intersection_area(const Circle& a, const Circle& b);

/// Exact area (m^2) of the union of two discs.
double union_area(const Circle& a, const Circle& b);

/// Sum of disc areas minus the sum of pairwise intersections (the left side of ARPC
/// Equation 1). Exact for one or two circles; for more it is the pairwise inclusion-exclusion
/// truncation, which can undercount the union. O(n^2).
double pairwise_union_area(std::span<const Circle> circles);

/// Smallest radius (m) of a circle centred at `center` that contains both discs.
double enclosing_radius(Vec2 center, const Circle& a, const Circle& b);

/// The smallest circle that contains both discs.
Circle smallest_enclosing_circle(const Circle& a, const Circle& b);

}  // namespace sf
