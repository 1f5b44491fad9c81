#pragma once
// Parameters of the foot-bot motion model and of CPFA-ARGoS's open-loop mover (BaseController).
#include <array>
#include <cstdint>
#include <string_view>

#include "core/fields.h"

namespace sf {

/// What a proximity ray reports for a body its sensor lies inside.
enum class InsideBody : std::uint8_t {
  kNothing,    ///< no hit from that body (ARGoS: chipmunk's segment query starts inside a circle)
  kSaturated,  ///< reading 1, whatever the sensor faces
};
inline constexpr std::array<std::string_view, 2> kSensorInsideNames = {"nothing", "saturated"};

/// How touching robots interact.
enum class ContactModel {
  kPush,        ///< overlapping discs pushed apart, half the overlap each (position level)
  kDynamics2d,  ///< ARGoS: velocity-level contacts with friction against bounded drive joints
};
inline constexpr std::array<std::string_view, 2> kContactModelNames = {"push", "dynamics2d"};

/// How a body answers a new wheel command within a tick.
enum class DriveModel { kIdeal, kDynamics2d };
inline constexpr std::array<std::string_view, 2> kDriveModelNames = {"ideal", "dynamics2d"};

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
  /// The same extra tick on turns (the reference: Stop() sends no zero command after a turn
  /// either). With drive_model = ideal it traps a robot in a left-right limit cycle for
  /// heading errors in (0.100, 0.114) rad; dynamics2d's one-step lag breaks that cycle as it
  /// does in ARGoS (docs/fidelity.md, "Motion model").
  bool coast_tick_turns = true;
  /// Zero-command ticks between consecutive primitives (plan + pop in the reference).
  std::int64_t idle_ticks_between_primitives = 2;
  double proximity_range_m = 0.1;         ///< foot-bot IR ring range
  double avoidance_half_cone_deg = 37.5;  ///< obstacle-in-front cone of CollisionDetection
  double avoidance_step_m = 0.08;         ///< back-off step queued after the avoidance turn
  double destination_noise_stdev = 0.0;   ///< x distance to previous target (reference quirk)
  /// ARGoS's dynamics2d: each tick is `physics_substeps` chipmunk steps, which move a body
  /// before they solve its velocity, so the first step of a tick still moves with the last
  /// tick's velocity; the drive follows the wheel speeds through a joint of bounded force.
  DriveModel drive_model = DriveModel::kDynamics2d;
  std::int64_t physics_substeps = 10;  ///< dynamics2d iterations per tick
  double drive_max_force_n = 15.0;     ///< foot-bot differential-steering max force
  double robot_mass_kg = 1.68;         ///< foot-bot body 1.6 kg + gripper 0.08 kg
  ContactModel contact_model = ContactModel::kDynamics2d;
  double robot_friction = 0.49;  ///< between two robots (chipmunk: 0.7 x 0.7)
  /// Radius of the foot-bot's gripper shape, a disc centred on the front edge of the body that
  /// other robots' proximity rays hit (ARGoS); 0: no gripper.
  double gripper_radius_m = 0.01;
  /// A proximity sensor inside another body reads nothing from it (ARGoS: a chipmunk segment
  /// query that starts inside a circle misses it) or 1 (saturated).
  InsideBody sensor_inside_body = InsideBody::kNothing;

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
              "turns also move one extra tick (reference; with drive_model = ideal it can trap "
              "robots in a turn limit cycle)");
    v.integer("idle_ticks_between_primitives", idle_ticks_between_primitives, {0, 16},
              "zero-command ticks between primitives (reference: 2)");
    v.real("proximity_range_m", proximity_range_m, {0.0, 1.0}, "m", "IR proximity ring range");
    v.real("avoidance_half_cone_deg", avoidance_half_cone_deg, {0.0, 180.0}, "deg",
           "half-angle of the front cone that triggers collision avoidance");
    v.real("avoidance_step_m", avoidance_step_m, {0.0, 1.0}, "m",
           "forward step queued after an avoidance turn");
    v.real("destination_noise_stdev", destination_noise_stdev, {0.0, 10.0}, "",
           "target noise sigma as a multiple of the distance to the previous target");
    visit_enum(v, "drive_model", drive_model, kDriveModelNames,
               "ideal (wheel speeds act at once) or dynamics2d (ARGoS: one sub-step late, "
               "bounded force)");
    v.integer("physics_substeps", physics_substeps, {1, 1000},
              "physics steps per tick of the dynamics2d drive model (ARGoS: 10)");
    v.real("drive_max_force_n", drive_max_force_n, {0.001, 1e6, true}, "N",
           "force that drags a body to its wheel speed (dynamics2d; foot-bot 15)");
    v.real("robot_mass_kg", robot_mass_kg, {0.001, 1e6, true}, "kg",
           "robot mass (dynamics2d; foot-bot 1.6 + gripper 0.08)");
    visit_enum(v, "contact_model", contact_model, kContactModelNames,
               "robot contacts: dynamics2d (ARGoS: a robot cannot shove another, it stalls or "
               "slides) or push (overlaps pushed apart symmetrically)");
    v.real("robot_friction", robot_friction, {0.0, 10.0}, "",
           "friction coefficient between two robots (dynamics2d contacts; ARGoS 0.49)");
    v.real("gripper_radius_m", gripper_radius_m, {0.0, 0.05}, "m",
           "gripper disc at the front edge seen by proximity rays (ARGoS foot-bot 0.01; 0: none)");
    visit_enum(v, "sensor_inside_body", sensor_inside_body, kSensorInsideNames,
               "a proximity sensor inside another body reads nothing (ARGoS) or saturated (1)");
  }
};

}  // namespace sf
