#include "motion/spiral.h"

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

constexpr std::int64_t kLegsPerCircuit = 4;
/// Clipped waypoints closer than this are the same point (no extra drive to a leg start).
constexpr double kSamePointM = 1e-9;

Vec2 clamp_to(Vec2 p, double half_m) {
  return {std::clamp(p.x, -half_m, half_m), std::clamp(p.y, -half_m, half_m)};
}

double chebyshev(Vec2 a, Vec2 b) { return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)); }

Vec2 clamp_around(Vec2 p, Vec2 centre, double half_m) {
  return centre + clamp_to(p - centre, half_m);
}

/// An axis-aligned leg lies outside the clip square if its track (the fixed coordinate) is
/// beyond the edge, or its span along the moving coordinate misses the square.
bool leg_outside(Vec2 a, Vec2 b, double half_m) {
  const bool vertical = a.x == b.x;
  const double fixed = vertical ? a.x : a.y;
  const double lo = vertical ? std::min(a.y, b.y) : std::min(a.x, b.x);
  const double hi = vertical ? std::max(a.y, b.y) : std::max(a.x, b.x);
  return std::abs(fixed) > half_m || hi < -half_m || lo > half_m;
}

/// A leg whose end lies beyond the radius keeps a part of positive length inside the radius
/// square if it starts inside it (the previous corner did) and not on its far edge.
bool cut_leg_inside(const SquareSpiral& s, Vec2 end) {
  const Vec2 cut = clamp_around(end, s.centre, s.max_radius_m);
  return chebyshev(s.leg_start, s.centre) <= s.max_radius_m &&
         distance_sq(cut, s.leg_start) > kSamePointM * kSamePointM;
}

/// Skips legs outside the clip square, starting at the current leg, and applies both finish
/// rules. Returns false if the spiral finished.
bool settle(SquareSpiral& s) {
  for (std::int64_t skipped = 0;; ++skipped) {
    const Vec2 end = s.leg_end();
    if (chebyshev(end, s.centre) > s.max_radius_m) {
      if (!cut_leg_inside(s, end)) break;
      s.final_leg = true;
    }
    if (!leg_outside(s.leg_start, clamp_around(end, s.centre, s.max_radius_m), s.clip_half_m))
      return true;
    if (s.final_leg || skipped + 1 >= kLegsPerCircuit) break;
    s.leg_start = end;
    ++s.leg;
  }
  s.done = true;
  return false;
}

}  // namespace

std::int64_t spiral_leg_gaps(std::int64_t leg, std::int64_t robot_index, std::int64_t robots) {
  const std::int64_t circuit = leg / kLegsPerCircuit;
  const std::int64_t side = leg % kLegsPerCircuit;  // 0 N, 1 E, 2 S, 3 W
  const std::int64_t i = robot_index;
  const std::int64_t r = robots;
  const std::int64_t north_east = circuit == 0 ? i : (2 * circuit - 1) * r + 2 * i;
  if (side < 2) return north_east;
  return north_east + (circuit == 0 ? i : r);
}

Vec2 spiral_leg_direction(std::int64_t leg) {
  switch (leg % kLegsPerCircuit) {
    case 0:
      return {0.0, 1.0};
    case 1:
      return {1.0, 0.0};
    case 2:
      return {0.0, -1.0};
    default:
      return {-1.0, 0.0};
  }
}

Vec2 SquareSpiral::leg_end() const {
  const double length_m = static_cast<double>(spiral_leg_gaps(leg, robot_index, robots)) * gap_m;
  return leg_start + spiral_leg_direction(leg) * length_m;
}

Vec2 SquareSpiral::leg_target() const {
  return clamp_to(clamp_around(leg_end(), centre, max_radius_m), clip_half_m);
}

std::int64_t SquareSpiral::leg_steps() const {
  if (!(max_step_m < kUnboundedM)) return 1;
  const double length_m = distance(clamp_to(leg_start, clip_half_m), leg_target());
  return std::max<std::int64_t>(1,
                                static_cast<std::int64_t>(std::ceil(length_m / max_step_m - 1e-9)));
}

Vec2 SquareSpiral::waypoint() const {
  if (to_leg_start) return clamp_to(leg_start, clip_half_m);
  const Vec2 end = leg_target();
  if (!(max_step_m < kUnboundedM)) return end;
  const std::int64_t steps = leg_steps();
  if (step + 1 >= steps) return end;
  const Vec2 start = clamp_to(leg_start, clip_half_m);
  return start + (end - start) * (static_cast<double>(step + 1) / static_cast<double>(steps));
}

void SquareSpiral::advance() {
  if (done) return;
  ++waypoints_reached;
  if (to_leg_start) {
    to_leg_start = false;
    return;
  }
  if (step + 1 < leg_steps()) {
    ++step;
    return;
  }
  step = 0;
  if (final_leg) {
    done = true;
    return;
  }
  const Vec2 reached = leg_target();
  leg_start = leg_end();
  ++leg;
  if (!settle(*this)) return;
  to_leg_start = distance_sq(clamp_to(leg_start, clip_half_m), reached) > kSamePointM * kSamePointM;
}

namespace {

SquareSpiral make_spiral(Vec2 centre, double gap_m, double max_radius_m, double clip_half_m,
                         std::int64_t robot_index, std::int64_t robots) {
  SquareSpiral s;
  s.centre = centre;
  s.leg_start = centre;
  s.gap_m = gap_m;
  s.max_radius_m = max_radius_m;
  s.clip_half_m = clip_half_m;
  s.robot_index = robot_index;
  s.robots = robots;
  // The robot starts at the centre; it needs a first drive if the first inside leg starts
  // elsewhere.
  if (settle(s)) s.to_leg_start = distance_sq(clamp_to(s.leg_start, clip_half_m), centre) > 0.0;
  return s;
}

}  // namespace

SquareSpiral make_ddsa_spiral(Vec2 nest, std::int64_t robot_index, std::int64_t robots,
                              double gap_m, double clip_half_m) {
  return make_spiral(nest, gap_m, kUnboundedM, clip_half_m, robot_index, robots);
}

SquareSpiral make_square_spiral(Vec2 centre, double gap_m, double max_radius_m,
                                double clip_half_m) {
  return make_spiral(centre, gap_m, max_radius_m, clip_half_m, 1, 1);
}

bool spiral_advance_if_reached(SquareSpiral& spiral, Vec2 position, double tolerance_m) {
  // A clipped leg can be shorter than the tolerance: move past every waypoint already reached.
  constexpr int kMaxAdvancesPerCall = 8;
  bool changed = false;
  for (int n = 0; n < kMaxAdvancesPerCall && !spiral.finished(); ++n) {
    if (distance_sq(position, spiral.waypoint()) > tolerance_m * tolerance_m) break;
    spiral.advance();
    changed = true;
  }
  return changed;
}

}  // namespace sf
