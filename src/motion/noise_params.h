#pragma once
// Sensing and motion noise (the `noise` section): how far the robots are from ideal. Every key
// is 0 by default, and a key at 0 draws nothing and costs nothing, so the default runs are
// those of the noise-free model bit for bit. Each kind of noise draws from its own stream per
// robot (core/rng.h: kLocalisationNoise, kMotionError, kProximityNoise, kDetectionNoise; index =
// robot id). See docs/fidelity.md, "Noise".
#include "core/fields.h"

namespace sf {

struct NoiseParams {
  /// Localisation: the controller (and the mover's planner) sees its position with this
  /// Gaussian error per axis, a fresh reading each tick it reads it. Physics stays true.
  double position_sigma_m = 0.0;
  /// ... and its heading with this Gaussian error.
  double heading_sigma_rad = 0.0;
  /// Motion: a drive planned to take N ticks takes round(N (1 + e)), e ~ N(0, sigma), per
  /// primitive (at least one tick).
  double drive_error_sigma = 0.0;
  /// The same for turns (planned turns, avoidance turns, wall turns).
  double turn_error_sigma = 0.0;
  /// Per tick each wheel loses a fraction |N(0, sigma)| (clipped to [0, 1]) of its travel, so
  /// robots fall short and veer.
  double wheel_slip_sigma = 0.0;
  /// IR ring: additive Gaussian error on each reading of a sensor that sees something (reading
  /// units, [0, 1]; the result is clipped to [0, 1]).
  double proximity_sigma = 0.0;
  /// IR ring: probability that a sensor that sees something reads nothing this tick.
  double proximity_miss_probability = 0.0;
  /// Resource sensor: probability that a scan that would find a resource finds nothing.
  double detection_miss_probability = 0.0;

  bool localisation() const { return position_sigma_m > 0.0 || heading_sigma_rad > 0.0; }
  bool motion_error() const { return drive_error_sigma > 0.0 || turn_error_sigma > 0.0; }
  bool wheel_slip() const { return wheel_slip_sigma > 0.0; }
  bool proximity() const { return proximity_sigma > 0.0 || proximity_miss_probability > 0.0; }
  bool detection() const { return detection_miss_probability > 0.0; }

  void visit_fields(FieldVisitor& v) {
    v.real("position_sigma_m", position_sigma_m, {0.0, 10.0}, "m",
           "localisation error per axis seen by controller and planner (0: exact)");
    v.real("heading_sigma_rad", heading_sigma_rad, {0.0, 3.2}, "rad",
           "heading error seen by controller and planner (0: exact)");
    v.real("drive_error_sigma", drive_error_sigma, {0.0, 1.0}, "",
           "per-drive multiplicative error on its duration (fraction; 0: exact)");
    v.real("turn_error_sigma", turn_error_sigma, {0.0, 1.0}, "",
           "per-turn multiplicative error on its duration (fraction; 0: exact)");
    v.real("wheel_slip_sigma", wheel_slip_sigma, {0.0, 1.0}, "",
           "per-tick fraction |N(0, sigma)| of each wheel's travel lost (0: no slip)");
    v.real("proximity_sigma", proximity_sigma, {0.0, 1.0}, "",
           "additive error on each IR reading that sees something (reading units; 0: exact)");
    v.real("proximity_miss_probability", proximity_miss_probability, {0.0, 1.0}, "",
           "probability that an IR sensor that sees something reads nothing");
    v.real("detection_miss_probability", detection_miss_probability, {0.0, 1.0}, "",
           "probability that a resource scan that would find one finds nothing");
  }
};

}  // namespace sf
