#include "controllers/cpfa/cpfa_robot.h"

#include <cmath>

#include "core/angle.h"

namespace sf {

namespace {

Vec2 step_target(const CpfaStep& s, double turn_rad) {
  return s.in.position + Vec2::from_polar(s.k.params->search_step_m, s.in.heading_rad + turn_rad);
}

void start_searching(CpfaRobot& r) {
  r.search_time = 0;
  r.state = CpfaState::kSearching;
}

}  // namespace

void cpfa_random_departure(CpfaRobot& r, const CpfaStep& s) {
  const double h = s.k.forage_half_m;
  const double along = r.rng.uniform(-h, h);
  Vec2 target;
  switch (r.rng.below(4)) {
    case 0:
      target = {along, h};
      break;  // north
    case 1:
      target = {along, -h};
      break;  // south
    case 2:
      target = {h, along};
      break;  // east
    default:
      target = {-h, along};
      break;  // west
  }
  s.out.go_to(target, /*to_nest=*/true);  // the reference sets the nest flag: no noise
  r.informed = false;
  r.using_site_fidelity = false;
}

void cpfa_departing(CpfaRobot& r, const CpfaStep& s) {
  const double d = distance(s.in.position, s.in.target);
  if (s.in.clock.decision_tick() && !r.informed) {
    // The (0,0) guard keeps robots from searching before they first reached the nest centre.
    if (r.rng.uniform01() < s.k.params->prob_switch_to_search && !(s.in.target == kNestCentre)) {
      s.out.stop = true;
      start_searching(r);
      s.out.go_to(step_target(s, wrap_two_pi(r.rng.normal(0.0, s.k.omega_rad))), false);
    } else if (d < s.k.target_tolerance_m) {
      cpfa_random_departure(r, s);
    }
  }
  if (r.informed && d < s.k.target_tolerance_m) {
    start_searching(r);
    r.using_site_fidelity = false;
  }
}

bool cpfa_try_pickup(CpfaRobot& r, const CpfaStep& s) {
  const CpfaParams& p = *s.k.params;
  const std::int32_t found = s.in.resources.first_within(p.food_detection_radius_m);
  if (found < 0) return false;
  s.out.pickup = found;
  r.holding_food = true;
  r.update_fidelity = true;
  r.site_fidelity = s.in.position;
  r.resource_density = 1 + s.in.resources.count_within(p.density_radius_m, found);
  r.state = CpfaState::kSurveying;
  s.out.go_to(kNestCentre, true);
  return true;
}

bool cpfa_search_target_reached(const CpfaStep& s) {
  const double d_sq = distance_sq(s.in.position, s.in.target);
  const double tol = s.k.target_tolerance_m;
  return s.k.params->squared_reached_quirk ? d_sq < tol : d_sq < tol * tol;
}

void cpfa_give_up(CpfaRobot& r, const CpfaStep& s) {
  ++r.counters.give_ups;
  s.out.go_to(kNestCentre, true);
  r.using_site_fidelity = false;
  r.update_fidelity = false;
  r.state = CpfaState::kReturning;
}

void cpfa_uninformed_step(CpfaRobot& r, const CpfaStep& s) {
  s.out.go_to(step_target(s, r.rng.normal(0.0, s.k.omega_rad)), false);
}

void cpfa_informed_step(CpfaRobot& r, const CpfaStep& s) {
  const CpfaParams& p = *s.k.params;
  const double t = static_cast<double>(r.search_time++);
  const double sigma =
      s.k.omega_rad + (4.0 * kPi - s.k.omega_rad) * std::exp(-p.rate_informed_search_decay * t);
  s.out.go_to(step_target(s, wrap_pi(r.rng.normal(0.0, sigma))), false);
}

void cpfa_searching(CpfaRobot& r, const CpfaStep& s) {
  if (!r.holding_food && cpfa_try_pickup(r, s)) return;
  if (r.holding_food || !cpfa_search_target_reached(s)) return;
  if (r.rng.uniform01() < s.k.params->prob_return_to_nest) {
    cpfa_give_up(r, s);
  } else if (!r.informed) {
    cpfa_uninformed_step(r, s);
  } else if (distance(s.in.position, s.in.target) < s.k.target_tolerance_m) {
    cpfa_informed_step(r, s);
  }
}

void cpfa_surveying(CpfaRobot& r, const CpfaStep& s) {
  constexpr double kReferenceHalfPi = 3.14 / 2.0;  // the reference's literal, not pi/2
  if (r.survey_count <= 4) {
    const double direction = r.survey_count * kReferenceHalfPi;
    s.out.go_to(s.in.position + Vec2::from_polar(s.k.params->search_step_m, direction), true);
    if (std::abs(wrap_pi(s.in.heading_rad - direction)) < s.k.angle_tolerance_rad) ++r.survey_count;
    return;
  }
  s.out.go_to(kNestCentre, true);
  r.state = CpfaState::kReturning;
  r.survey_count = 0;
}

void cpfa_deliver(CpfaRobot& r, const CpfaStep& s, PheromoneList& pheromones) {
  const CpfaParams& p = *s.k.params;
  const double lay_probability =
      poisson_cdf(static_cast<double>(r.resource_density), p.rate_laying_pheromone);
  s.out.deliver = true;
  r.holding_food = false;
  if (r.rng.uniform01() < lay_probability && r.update_fidelity) {
    const auto& clock = s.in.clock;
    const double created_s = p.floor_pheromone_time
                                 ? static_cast<double>(clock.tick / clock.ticks_per_second)
                                 : clock.time_s;
    pheromones.lay(r.site_fidelity, created_s);
    ++r.counters.pheromones_laid;
  }
}

bool cpfa_informed_departure(CpfaRobot& r, const CpfaStep& s, const PheromoneList& pheromones) {
  const CpfaParams& p = *s.k.params;
  const double fidelity_probability =
      poisson_cdf(static_cast<double>(r.resource_density), p.rate_site_fidelity);
  if (r.update_fidelity && r.rng.uniform01() < fidelity_probability) {
    s.out.go_to(r.site_fidelity, false);
    r.informed = true;
    r.using_site_fidelity = true;
    ++r.counters.site_fidelity_trips;
    return true;
  }
  if (auto site = pheromones.choose(r.rng)) {
    s.out.go_to(*site, false);
    r.informed = true;
    r.using_site_fidelity = false;
    ++r.counters.pheromone_trips;
    return true;
  }
  return false;
}

void cpfa_leave_nest(CpfaRobot& r) {
  r.state = CpfaState::kDeparting;
  r.holding_food = false;
}

void cpfa_returning(CpfaRobot& r, const CpfaStep& s, PheromoneList* pheromones) {
  if (!s.in.in_nest || pheromones == nullptr) {
    s.out.go_to(kNestCentre, true);
    return;
  }
  if (r.holding_food) cpfa_deliver(r, s, *pheromones);
  if (!cpfa_informed_departure(r, s, *pheromones)) {
    cpfa_random_departure(r, s);
    ++r.counters.random_trips;
  }
  cpfa_leave_nest(r);
}

void append_cpfa_counters(const CpfaCounters& total,
                          std::vector<std::pair<std::string, double>>& extras) {
  extras.emplace_back("site_fidelity_trips", total.site_fidelity_trips);
  extras.emplace_back("pheromone_trips", total.pheromone_trips);
  extras.emplace_back("random_trips", total.random_trips);
  extras.emplace_back("pheromones_laid", total.pheromones_laid);
  extras.emplace_back("give_ups", total.give_ups);
}

}  // namespace sf
