#pragma once
// Parameters of the foot-bot motion model and of CPFA-ARGoS's open-loop mover (BaseController).
#include "core/fields.h"

namespace sf {

struct MotionParams {
  double forward_speed_mps = 0.16;  ///< RobotForwardSpeed 16 cm/s
  double rotation_speed_mps =
      0.08;  ///< wheel speed during in-place turns (RobotRotationSpeed 8 cm/s)
  double target_distance_tolerance_m = 0.05;
  double target_angle_tolerance_rad = 0.1;
  double nest_distance_tolerance_m = 0.05;
  double nest_angle_tolerance_rad = 0.1;
  /// Turn-duration constant of BaseController (cm of wheel travel per degree). The reference uses
  /// 0.105, which under-rotates by ~14%; the geometric value is 0.1222 (wheel base/2 * pi/180 in
  /// cm).
  double turn_cm_per_deg = 0.105;
  /// Reference quirk: a drive runs one tick longer than planned (the zero command arrives late):
  /// an 8 cm search step covers 9 cm.
  bool coast_tick = true;
  /// The same extra tick on turns. Off by default: with ideal kinematics it traps a robot in a
  /// left-right limit cycle for heading errors in (0.100, 0.114) rad, which ARGoS runs do not
  /// show (docs/fidelity.md, "Motion model").
  bool coast_tick_turns = false;
  /// Zero-command ticks between consecutive primitives (plan + pop in the reference).
  std::int64_t idle_ticks_between_primitives = 2;
  double proximity_range_m = 0.1;         ///< foot-bot IR ring range
  double avoidance_half_cone_deg = 37.5;  ///< obstacle-in-front cone of CollisionDetection
  double avoidance_step_m = 0.08;         ///< back-off step queued after the avoidance turn
  double destination_noise_stdev = 0.0;   ///< x distance to previous target (reference quirk)

  void visit_fields(FieldVisitor& v) {
    v.real("forward_speed_mps", forward_speed_mps, {0.001, 10.0, true}, "m/s",
           "forward wheel speed");
    v.real("rotation_speed_mps", rotation_speed_mps, {0.001, 10.0, true}, "m/s",
           "wheel speed during in-place turns");
    v.real("target_distance_tolerance_m", target_distance_tolerance_m, {0.0, 10.0, true}, "m",
           "a target counts as reached within this distance");
    v.real("target_angle_tolerance_rad", target_angle_tolerance_rad, {0.0, 3.2, true}, "rad",
           "heading error below which the mover drives instead of turning");
    v.real("nest_distance_tolerance_m", nest_distance_tolerance_m, {0.0, 10.0, true}, "m",
           "distance tolerance while heading to the nest");
    v.real("nest_angle_tolerance_rad", nest_angle_tolerance_rad, {0.0, 3.2, true}, "rad",
           "angle tolerance while heading to the nest");
    v.real("turn_cm_per_deg", turn_cm_per_deg, {0.01, 1.0, true}, "cm/deg",
           "turn duration constant (reference 0.105; geometric 0.1222)");
    v.boolean("coast_tick", coast_tick, "drives move one extra tick (reference quirk)");
    v.boolean("coast_tick_turns", coast_tick_turns,
              "turns also move one extra tick (can trap robots in a turn limit cycle)");
    v.integer("idle_ticks_between_primitives", idle_ticks_between_primitives, {0, 16},
              "zero-command ticks between primitives (reference: 2)");
    v.real("proximity_range_m", proximity_range_m, {0.0, 1.0}, "m", "IR proximity ring range");
    v.real("avoidance_half_cone_deg", avoidance_half_cone_deg, {0.0, 180.0}, "deg",
           "half-angle of the front cone that triggers collision avoidance");
    v.real("avoidance_step_m", avoidance_step_m, {0.0, 1.0}, "m",
           "forward step queued after an avoidance turn");
    v.real("destination_noise_stdev", destination_noise_stdev, {0.0, 10.0}, "",
           "target noise sigma as a multiple of the distance to the previous target");
  }
};

}  // namespace sf
