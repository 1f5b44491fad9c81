#include "controllers/ddsa/ddsa_controller.h"

#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/cpfa/spiral_search.h"

namespace sf {

void DdsaNest::append_extras(Extras& extras) const {
  extras.emplace_back("ddsa_spiral_deliveries", static_cast<double>(spiral_deliveries_));
  extras.emplace_back("ddsa_fallback_deliveries", static_cast<double>(fallback_deliveries_));
  extras.emplace_back("ddsa_spirals_finished", static_cast<double>(spirals_finished_));
}

DdsaController::DdsaController(const ControllerContext& context, const CpfaParams& cpfa,
                               const DdsaParams& ddsa)
    : params_(&ddsa),
      constants_(make_cpfa_constants(context, cpfa)),
      robot_count_(context.robots),
      robots_(static_cast<size_t>(context.robots)) {
  const std::vector<CpfaRobot> robots = make_cpfa_robots(context);
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    robots_[i].cpfa = robots[i];
    robots_[i].spiral = fresh_spiral(i);
    robots_[i].resume = kNestCentre;  // every spiral starts at the nest centre
  }
}

SquareSpiral DdsaController::fresh_spiral(std::uint32_t robot) const {
  return make_ddsa_spiral(kNestCentre, static_cast<std::int64_t>(robot) + 1, robot_count_,
                          params_->gap_m, constants_.forage_half_m);
}

void DdsaController::to_spiral(DdsaRobot& r, const CpfaStep& s) {
  if (r.target_pending) {
    s.out.go_to(r.resume, /*to_nest=*/r.resume == kNestCentre);
    r.target_pending = false;
  }
  const double tol = constants_.target_tolerance_m;
  if (distance_sq(s.in.position, r.resume) > tol * tol) return;
  r.mode = DdsaMode::kSpiral;
  spiral_search_start(r.spiral, s);
}

void DdsaController::spiral(std::uint32_t robot, const CpfaStep& s) {
  DdsaRobot& r = robots_[robot];
  switch (spiral_search_step(r.cpfa, r.spiral, s)) {
    case SpiralSearchOutcome::kSearching:
      return;
    case SpiralSearchOutcome::kPickedUp:
      // DDSA has no survey: straight home (cpfa_try_pickup already aimed at the nest).
      r.cpfa.state = CpfaState::kReturning;
      r.resume = s.in.position;
      r.mode = DdsaMode::kReturning;
      return;
    case SpiralSearchOutcome::kFinished:
      break;
  }
  r.finish_unreported = true;
  if (params_->after_spiral == DdsaAfterSpiral::kRestart) {
    r.spiral = fresh_spiral(robot);
    r.resume = kNestCentre;
    r.target_pending = true;
    r.mode = DdsaMode::kToSpiral;
    to_spiral(r, s);
    return;
  }
  r.mode = DdsaMode::kFallback;
  r.cpfa.state = CpfaState::kSearching;
  r.cpfa.informed = false;
  r.cpfa.search_time = 0;
  cpfa_uninformed_step(r.cpfa, s);
}

void DdsaController::returning(DdsaRobot& r, const CpfaStep& s, Nest* nest) {
  if (nest == nullptr) {
    s.out.go_to(kNestCentre, /*to_nest=*/true);
    return;
  }
  s.out.deliver = true;
  r.cpfa.holding_food = false;
  nest->note_delivery(/*fallback=*/false);
  r.mode = DdsaMode::kToSpiral;
  r.target_pending = true;
}

/// CPFA's uninformed search without site fidelity or pheromones: at the nest, deliver and head
/// for a random boundary point.
void DdsaController::fallback(DdsaRobot& r, const CpfaStep& s, Nest* nest) {
  if (r.cpfa.state != CpfaState::kReturning || nest == nullptr) {
    cpfa_state_step(r.cpfa, s, nullptr);
    return;
  }
  if (r.cpfa.holding_food) {
    s.out.deliver = true;
    nest->note_delivery(/*fallback=*/true);
  }
  cpfa_random_departure(r.cpfa, s);
  cpfa_leave_nest(r.cpfa);
}

void DdsaController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  DdsaRobot& r = robots_[robot];
  const CpfaStep s{constants_, in, out};
  if (nest != nullptr && r.finish_unreported) {
    nest->note_spiral_finished();
    r.finish_unreported = false;
  }
  switch (r.mode) {
    case DdsaMode::kToSpiral:
      to_spiral(r, s);
      break;
    case DdsaMode::kSpiral:
      spiral(robot, s);
      break;
    case DdsaMode::kReturning:
      returning(r, s, nest);
      break;
    case DdsaMode::kFallback:
      fallback(r, s, nest);
      break;
  }
}

}  // namespace sf
