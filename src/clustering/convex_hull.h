#pragma once
// Convex hull of 2-D points (Andrew's monotone chain). The cluster map keeps each cluster's
// hull so that "max member distance from the centre" costs O(hull) instead of O(members):
// the farthest point of a set from any location is always a hull vertex.
#include <span>
#include <vector>

#include "core/vec2.h"

namespace sf {

/// Writes the hull of `points` to `hull` in counter-clockwise order starting from the
/// lowest-x (then lowest-y) point, without collinear or repeated vertices; fewer than three
/// distinct points give those points. Sorts `points` in place (it is scratch).
void convex_hull(std::vector<Vec2>& points, std::vector<Vec2>& hull);

/// True when p lies inside or on the boundary of a hull from convex_hull() with at least
/// three vertices (false for smaller hulls). O(log hull size).
bool hull_contains(std::span<const Vec2> hull, Vec2 p);

/// Largest distance (m) from `from` to any of `points`; 0 if empty.
double max_distance(std::span<const Vec2> points, Vec2 from);

}  // namespace sf
