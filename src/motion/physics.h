#pragma once
// Foot-bot body physics on plain arrays: differential-drive kinematics, robot-robot and
// robot-arena contact resolution, and the 24-ray IR proximity ring.
#include <cstdint>
#include <span>

#include "core/vec2.h"
#include "motion/neighbours.h"

namespace sf {

/// Integrates wheel speeds over dt. Primitives are pure turns or pure drives, for which the
/// mid-point heading update is exact.
/// `heading_dirs` caches (cos, sin) of each heading: a drive reuses it, a turn refreshes it.
void integrate_differential_drive(std::span<Vec2> positions, std::span<double> headings_rad,
                                  std::span<Vec2> heading_dirs, std::span<const double> left_mps,
                                  std::span<const double> right_mps, double dt_s,
                                  double wheel_base_m);

/// Pushes overlapping discs apart (half the overlap each, lower id first) and keeps every
/// robot inside the arena square [-half, half]^2. `near` must hold every pair that can
/// touch (built with a radius of at least 2 radius_m plus any drift since it was built).
void resolve_contacts(std::span<Vec2> positions, double radius_m, double arena_half_m,
                      const NeighbourList& near, int iterations);

/// The foot-bot proximity ring: 24 IR sensors at 7.5 + 15 k degrees, range `range_m`,
/// mounted on the body radius. Returns CPFA's collision vector: the average over all sensors
/// of reading x unit vector, in the robot frame (x = forward). Zero when nothing is in range.
/// `near` must hold every robot within 2 radius_m + range_m (it may hold more).
Vec2 proximity_vector(std::uint32_t robot, std::span<const Vec2> positions, Vec2 heading_dir,
                      const NeighbourList& near, double radius_m, double range_m);

/// ARGoS foot-bot proximity reading for an obstacle at distance d from the sensor.
double proximity_reading(double distance_m);

}  // namespace sf
