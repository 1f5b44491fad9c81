#include "clustering/convex_hull.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

/// > 0 when o -> a -> b turns counter-clockwise.
double turn(Vec2 o, Vec2 a, Vec2 b) { return (a - o).cross(b - o); }

}  // namespace

void convex_hull(std::vector<Vec2>& points, std::vector<Vec2>& hull) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  hull.clear();
  if (points.size() < 3) {
    hull.assign(points.begin(), points.end());
    return;
  }
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const Vec2 p : points) {  // lower chain
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
}

bool hull_contains(std::span<const Vec2> hull, Vec2 p) {
  const std::size_t n = hull.size();
  if (n < 3) return false;
  const Vec2 o = hull[0];
  if (turn(o, hull[1], p) < 0.0 || turn(o, hull[n - 1], p) > 0.0) return false;
  // Binary search for the fan wedge (o, hull[lo], hull[lo + 1]) that holds p.
  std::size_t lo = 1;
  std::size_t hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (turn(o, hull[mid], p) >= 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return turn(hull[lo], hull[lo + 1], p) >= 0.0;
}

double max_distance(std::span<const Vec2> points, Vec2 from) {
  double max_sq = 0.0;
  for (const Vec2 p : points) max_sq = std::max(max_sq, distance_sq(p, from));
  return std::sqrt(max_sq);
}

}  // namespace sf
