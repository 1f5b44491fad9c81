#include "controllers/cpfa/spiral_search.h"

namespace sf {

void spiral_search_start(const SquareSpiral& spiral, const CpfaStep& s) {
  if (!spiral.finished()) s.out.go_to(spiral.waypoint(), /*to_nest=*/false);
}

SpiralSearchOutcome spiral_search_step(CpfaRobot& r, SquareSpiral& spiral, const CpfaStep& s) {
  if (spiral.finished()) return SpiralSearchOutcome::kFinished;
  if (s.in.clock.decision_tick() && !r.holding_food && cpfa_try_pickup(r, s))
    return SpiralSearchOutcome::kPickedUp;
  if (spiral_advance_if_reached(spiral, s.in.position, s.k.target_tolerance_m)) {
    if (spiral.finished()) return SpiralSearchOutcome::kFinished;
    s.out.go_to(spiral.waypoint(), /*to_nest=*/false);
  }
  return SpiralSearchOutcome::kSearching;
}

}  // namespace sf
