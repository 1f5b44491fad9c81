#include "controllers/cpfa/cpfa_controller.h"

#include "core/angle.h"

namespace sf {

void CpfaNest::fill_pheromones(Layer& layer) const {
  for (const auto& p : pheromones_.items()) layer.points.push_back({p.position, p.weight});
}

void CpfaNest::append_extras(Extras& extras) const {
  extras.emplace_back("pheromones_active", static_cast<double>(pheromones_.items().size()));
}

CpfaConstants make_cpfa_constants(const ControllerContext& context, const CpfaParams& params) {
  CpfaConstants k;
  k.params = &params;
  k.omega_rad = deg_to_rad(params.uninformed_search_variation_deg);
  k.forage_half_m = context.forage_half_m;
  k.target_tolerance_m = context.target_tolerance_m;
  k.angle_tolerance_rad = context.angle_tolerance_rad;
  return k;
}

std::vector<CpfaRobot> make_cpfa_robots(const ControllerContext& context) {
  std::vector<CpfaRobot> result(static_cast<size_t>(context.robots));
  for (size_t i = 0; i < result.size(); ++i)
    result[i].rng = Rng(context.seed, StreamPurpose::kRobot, i);
  return result;
}

CpfaController::CpfaController(const ControllerContext& context, const CpfaParams& params)
    : constants_(make_cpfa_constants(context, params)), robots_(make_cpfa_robots(context)) {}

void cpfa_state_step(CpfaRobot& r, const CpfaStep& s, PheromoneList* pheromones) {
  switch (r.state) {
    case CpfaState::kDeparting:
      cpfa_departing(r, s);
      break;
    case CpfaState::kSearching:
      if (s.in.clock.decision_tick()) cpfa_searching(r, s);
      break;
    case CpfaState::kReturning:
      cpfa_returning(r, s, pheromones);
      break;
    case CpfaState::kSurveying:
      cpfa_surveying(r, s);
      break;
  }
}

void CpfaController::append_extras(Extras& extras) const {
  CpfaCounters total;
  for (const auto& r : robots_) total += r.counters;
  append_cpfa_counters(total, extras);
}

void CpfaController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  const CpfaStep s{constants_, in, out};
  cpfa_state_step(robots_[robot], s, nest ? &nest->pheromones() : nullptr);
}

}  // namespace sf
