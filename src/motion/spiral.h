#pragma once
// The square-spiral search path shared by GPFA, ARPC and DDSA: a sequence of corner
// waypoints around a centre, legs N, E, S, W, N, ... Plain copyable state, so a robot can
// leave its spiral (pickup -> deliver) and resume where it left.
//
// Leg lengths (in gaps) follow the interlocking DDSA rule of Fricke et al. 2016 in the closed
// form of Lu et al. 2019, for robot i of R, circuit c = leg / 4 counted from 0:
//   N = E legs: i on circuit 0, (2c - 1) R + 2i after;  S = W legs: the N leg + i on circuit 0,
//   the N leg + R after.
// With i = R = 1 this is the plain spiral 1, 1, 2, 2, 3, 3, ... gaps. R spirals i = 1..R from a
// common centre interlock: together they lay tracks one gap apart, each robot's own R gaps apart.
//
// Bounds (both optional, +infinity by default):
//   max_radius_m  Chebyshev (square) distance from the centre. The first leg whose end corner
//                 would lie beyond it is driven only up to the radius square and is the last
//                 leg: it closes the outermost ring, so with radius r every point within
//                 floor(r / gap) * gap of the centre (Chebyshev) lies within gap / sqrt(2) of the
//                 path (DDSA's detection radius for its gap; gap / 2 between closed rings);
//   clip_half_m   legs are clipped to the square [-clip, clip]^2 centred on the world origin
//                 (the forage square): a leg whose track lies outside is skipped, and the robot
//                 drives from the clipped end of the last inside leg to the clipped start of the
//                 next; the spiral is finished once four legs in a row (a whole circuit) lie
//                 outside.
//   max_step_m    (optional, +infinity by default) a leg longer than this is driven as equal
//                 steps of at most max_step_m, each one a waypoint on the leg: an open-loop drive
//                 that starts with a small heading error then drifts off the leg by at most
//                 max_step_m times that error, not the whole leg's length times it.
#include <cstdint>
#include <limits>

#include "core/vec2.h"

namespace sf {

inline constexpr double kUnboundedM = std::numeric_limits<double>::infinity();

/// Length of leg `leg` (0 = the first N leg) in gaps, for robot `robot_index` (1..robots).
std::int64_t spiral_leg_gaps(std::int64_t leg, std::int64_t robot_index, std::int64_t robots);
/// Unit direction of leg `leg`: N, E, S, W in turn.
Vec2 spiral_leg_direction(std::int64_t leg);

struct SquareSpiral {
  Vec2 centre;
  double gap_m = 0.18;
  double max_radius_m = kUnboundedM;  ///< Chebyshev distance from the centre
  double clip_half_m = kUnboundedM;   ///< half-side of the clip square centred on (0, 0)
  std::int64_t robot_index = 1;       ///< i in 1..robots; 1 of 1 = the plain spiral
  std::int64_t robots = 1;
  double max_step_m = kUnboundedM;  ///< longest drive along a leg (waypoints in between)
  std::int64_t leg = 0;             ///< leg being driven
  std::int64_t step = 0;            ///< with max_step_m: the step of `leg` being driven, from 0
  Vec2 leg_start;                   ///< unclipped start corner of `leg`
  bool to_leg_start = false;  ///< heading first to the clipped start of `leg` (after skipped legs)
  bool final_leg = false;     ///< `leg` is cut at the radius and is the last one
  bool done = false;
  std::int64_t waypoints_reached = 0;  ///< advance() calls that moved on (telemetry)

  /// Where the robot should drive now (clipped). Meaningless once finished().
  Vec2 waypoint() const;
  /// The current waypoint was reached: move on to the next one (skipping legs outside the clip
  /// square; finishing after the leg cut at the radius, or after a whole circuit outside).
  void advance();
  bool finished() const { return done; }
  /// Unclipped, uncut end corner of the current leg.
  Vec2 leg_end() const;

 private:
  /// Clipped, cut end of the current leg.
  Vec2 leg_target() const;
  /// Equal steps the current leg is driven in (1 without max_step_m).
  std::int64_t leg_steps() const;
};

/// Plain spiral (legs 1, 1, 2, 2, ... gaps) around `centre`, finished at `max_radius_m`.
SquareSpiral make_square_spiral(Vec2 centre, double gap_m, double max_radius_m,
                                double clip_half_m = kUnboundedM);
/// DDSA spiral of robot `robot_index` (1..robots) around the nest, clipped to the forage square.
SquareSpiral make_ddsa_spiral(Vec2 nest, std::int64_t robot_index, std::int64_t robots,
                              double gap_m, double clip_half_m = kUnboundedM);

/// Following: advances past the current waypoint while the robot is within `tolerance_m` of it.
/// Returns true if the waypoint changed (the caller sets the new one as its target).
bool spiral_advance_if_reached(SquareSpiral& spiral, Vec2 position, double tolerance_m);

}  // namespace sf
