#pragma once
// Following a SquareSpiral (motion/spiral.h) as a search, for CPFA-derived robots (GPFA, DDSA,
// ARPC): the waypoints are driven in turn, and on half-second ticks the robot scans for
// resources exactly as CPFA's SEARCHING does (cpfa_try_pickup: within 0.13 m, lowest id first).
#include "controllers/cpfa/cpfa_robot.h"
#include "motion/spiral.h"

namespace sf {

enum class SpiralSearchOutcome : std::uint8_t {
  kSearching,  ///< still on the spiral
  kPickedUp,   ///< cpfa_try_pickup fired: the robot holds a resource, state SURVEYING, target nest
  kFinished,   ///< the last waypoint was reached without a find
};

/// Sets the spiral's current waypoint as the target (entering or resuming a spiral).
void spiral_search_start(const SquareSpiral& spiral, const CpfaStep& s);
/// One tick of spiral search: a scan on half-second ticks, then the next waypoint once the
/// current one is within the target tolerance.
SpiralSearchOutcome spiral_search_step(CpfaRobot& r, SquareSpiral& spiral, const CpfaStep& s);

}  // namespace sf
