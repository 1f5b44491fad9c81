#include "controllers/arpc/arpc_robot.h"

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

bool decision(const ArpcStep& s) { return s.in.clock.decision_tick(); }

void enter_searching(ArpcRobot& r) {
  r.phase = ArpcPhase::kCpfa;
  r.cpfa.state = CpfaState::kSearching;
  r.cpfa.search_time = 0;
}

/// CPFA's pickup, plus the trip bookkeeping, the stop (the running drive and the queue are
/// dropped, so the robot turns home at once) and the authors' skipped survey.
bool pickup(ArpcRobot& r, const ArpcStep& s) {
  if (!cpfa_try_pickup(r.cpfa, s.cpfa())) return false;
  s.out.stop = s.settings().stop_on_pickup;
  r.trip.found_on_leg |= r.phase == ArpcPhase::kRepulsionLeg;
  r.trip.found_in_spiral |= r.phase == ArpcPhase::kSpiral && r.mission_spiral;
  r.phase = ArpcPhase::kCpfa;
  r.awaiting_spiral = false;
  r.mission_spiral = false;
  if (!s.settings().survey) r.cpfa.state = CpfaState::kReturning;  // target: nest, set above
  return true;
}

void give_up(ArpcRobot& r, const ArpcStep& s) {
  cpfa_give_up(r.cpfa, s.cpfa());
  r.phase = ArpcPhase::kCpfa;
  r.lost = false;
}

/// Authors' code: a wall point at least 2 alpha from this trip's points (last draw otherwise).
void wall_target(ArpcRobot& r, const ArpcStep& s) {
  const ArpcSettings& k = s.settings();
  const double min_m = 2.0 * k.alpha_m;
  for (std::int64_t i = 0; i < k.wall_target_tries; ++i) {
    cpfa_random_departure(r.cpfa, s.cpfa());
    if (!r.memory.any_within(s.out.target, min_m)) break;
  }
}

void exhaust_spiral(ArpcRobot& r, const ArpcStep& s) {
  if (r.mission_spiral) {
    r.trip.spiral_exhausted = true;
    if (s.radio) s.radio->push_back(s.robot);
  }
  r.mission_spiral = false;
  enter_searching(r);
  r.cpfa.informed = false;
  if (s.settings().wall_targets_after_spiral) {
    r.wall_targets = true;
    cpfa_random_departure(r.cpfa, s.cpfa());  // the authors: one plain wall point first
  } else {
    cpfa_uninformed_step(r.cpfa, s.cpfa());
  }
}

/// Every spiral starts because an informed target gave nothing: the authors'
/// DetectLostResource, which also sets the lost-resource flag.
void start_spiral(ArpcRobot& r, const ArpcStep& s, Vec2 centre, bool mission) {
  const ArpcSettings& k = s.settings();
  r.lost = true;
  ++r.counters.lost_resource_events;
  r.phase = ArpcPhase::kSpiral;
  r.awaiting_spiral = false;
  r.mission_spiral = mission;
  r.cpfa.informed = false;
  r.spiral.archimedean = k.archimedean_spiral;
  if (k.archimedean_spiral) {
    r.spiral.arch = {centre, k.spiral_step_rad, r.spiral_growth_m_per_rad, k.tau_m, 0};
  } else {
    r.spiral.square = make_square_spiral(centre, k.spiral_gap_m, k.tau_m, k.forage_half_m);
  }
  if (r.spiral.finished()) return exhaust_spiral(r, s);
  s.out.go_to(r.spiral.waypoint(), false);
}

/// At an informed-step decision: start the repulsion target's spiral after the delay, or the
/// authors' lost-resource spiral on a CPFA-informed trip. True if a spiral started.
bool start_spiral_if_due(ArpcRobot& r, const ArpcStep& s) {
  const ArpcSettings& k = s.settings();
  if (r.cpfa.search_time < k.spiral_delay_steps) return false;
  if (r.awaiting_spiral) {
    start_spiral(r, s, r.spiral_centre, true);
    return true;
  }
  if (!k.informed_lost_spiral) return false;
  r.trip.lost_spiral = true;
  r.spiral_growth_m_per_rad = k.lost_spiral_growth_m_per_rad;  // never reset, as the authors'
  start_spiral(r, s, s.in.position, false);
  return true;
}

bool spiral_waypoint_reached(const ArpcRobot& r, const ArpcStep& s) {
  if (r.spiral.archimedean) return cpfa_search_target_reached(s.cpfa());
  const double tol = s.k.cpfa.target_tolerance_m;
  return distance_sq(s.in.position, r.spiral.waypoint()) <= tol * tol;
}

bool repulsion_chosen(ArpcRobot& r, const ArpcStep& s) {
  const double ramp_s = s.settings().repulsion_ramp_s;
  if (ramp_s <= 0.0) return true;
  return r.cpfa.rng.uniform01() < std::min(1.0, s.in.clock.time_s / ramp_s);
}

/// Site fidelity, a pheromone, a repulsion target, else CPFA's random boundary point.
void choose_departure(ArpcRobot& r, const ArpcStep& s, ArpcNest& nest) {
  CpfaRobot& c = r.cpfa;
  if (cpfa_informed_departure(c, s.cpfa(), nest.pheromones())) return;
  if (repulsion_chosen(r, s)) {
    if (const auto target = nest.choose_repulsion_target(s.robot, s.in.clock.time_s)) {
      s.out.go_to(*target, false);
      c.informed = true;
      c.using_site_fidelity = false;
      r.phase = ArpcPhase::kRepulsionLeg;
      r.trip.repulsion_trip = true;
      r.lost = false;  // the authors clear isLostResource when a low-cluster trip is chosen
      ++r.counters.repulsion_trips;
      return;
    }
  }
  cpfa_random_departure(c, s.cpfa());
  ++c.counters.random_trips;
}

void reset_trip(ArpcRobot& r, const ArpcSettings& k) {
  r.phase = ArpcPhase::kCpfa;
  r.trip = TripReport{};
  r.awaiting_spiral = false;
  r.mission_spiral = false;
  r.wall_targets = false;
  if (!k.lost_persists) r.lost = false;
}

}  // namespace

ArpcRobot make_arpc_robot(CpfaRobot cpfa, const ArpcSettings& settings) {
  ArpcRobot r;
  r.cpfa = cpfa;
  r.memory.configure(settings.bounded_memory ? static_cast<std::size_t>(settings.lambda) : 0);
  r.spiral_growth_m_per_rad = settings.spiral_growth_m_per_rad;
  r.start_pending = settings.start_searching;
  if (settings.start_searching) r.cpfa.state = CpfaState::kSearching;
  return r;
}

double arpc_return_probability(const ArpcRobot& r, const ArpcStep& s) {
  const double p_r = s.k.cpfa.params->prob_return_to_nest;
  return std::min(1.0, r.memory.full() ? p_r * s.settings().full_memory_return_factor : p_r);
}

void arpc_record_if_due(ArpcRobot& r, const ArpcStep& s) {
  const ArpcSettings& k = s.settings();
  if (s.in.clock.tick % k.record_period_ticks != 0) return;
  if (r.phase == ArpcPhase::kCpfa && r.cpfa.state != CpfaState::kSearching) return;
  const Vec2 p = s.in.position;
  if (std::max(std::abs(p.x), std::abs(p.y)) > k.forage_half_m) return;
  r.memory.record(p, k.alpha_m);
}

void arpc_searching(ArpcRobot& r, const ArpcStep& s) {
  CpfaRobot& c = r.cpfa;
  if (!c.holding_food && pickup(r, s)) return;
  if (c.holding_food || !cpfa_search_target_reached(s.cpfa())) return;
  if (c.rng.uniform01() < arpc_return_probability(r, s)) return give_up(r, s);
  if (r.wall_targets) return wall_target(r, s);  // before informed search (authors' order)
  if (!c.informed) return cpfa_uninformed_step(c, s.cpfa());
  if (distance(s.in.position, s.in.target) >= s.k.cpfa.target_tolerance_m) return;
  if (start_spiral_if_due(r, s)) return;
  cpfa_informed_step(c, s.cpfa());
}

void arpc_repulsion_leg(ArpcRobot& r, const ArpcStep& s) {
  if (decision(s) && pickup(r, s)) return;
  if (distance(s.in.position, s.in.target) >= s.k.cpfa.target_tolerance_m) return;
  r.spiral_centre = s.in.position;
  enter_searching(r);
  if (s.settings().spiral_delay_steps == 0) return start_spiral(r, s, r.spiral_centre, true);
  r.awaiting_spiral = true;  // informed steps first (authors' lost-resource rule)
  r.cpfa.informed = true;
}

void arpc_spiralling(ArpcRobot& r, const ArpcStep& s) {
  if (pickup(r, s)) return;
  if (!spiral_waypoint_reached(r, s)) return;
  if (s.settings().spiral_give_up && r.cpfa.rng.uniform01() < arpc_return_probability(r, s))
    return give_up(r, s);
  if (r.spiral.archimedean) {
    r.spiral.arch.advance();
  } else {
    spiral_advance_if_reached(r.spiral.square, s.in.position, s.k.cpfa.target_tolerance_m);
  }
  if (r.spiral.finished()) return exhaust_spiral(r, s);
  s.out.go_to(r.spiral.waypoint(), false);
}

void arpc_returning(ArpcRobot& r, const ArpcStep& s, ArpcNest* nest) {
  CpfaRobot& c = r.cpfa;
  if (!s.in.in_nest || nest == nullptr) {
    s.out.go_to(kNestCentre, true);
    return;
  }
  r.trip.found_food = c.holding_food;
  const auto [first, second] = r.memory.chronological();
  nest->report_trip(s.robot, first, second, r.trip);
  r.memory.clear();
  if (c.holding_food) cpfa_deliver(c, s.cpfa(), nest->pheromones());
  reset_trip(r, s.settings());
  choose_departure(r, s, *nest);
  if (r.lost) {  // persisting flag (a repulsion trip has cleared it): this trip sweeps walls
    r.wall_targets = true;
    ++r.counters.lost_trips;
  }
  cpfa_leave_nest(c);
}

void arpc_step(ArpcRobot& r, const ArpcStep& s, ArpcNest* nest) {
  if (r.start_pending) {  // authors' start: searching, heading for a random wall point
    r.start_pending = false;
    cpfa_random_departure(r.cpfa, s.cpfa());
    enter_searching(r);
    return;
  }
  arpc_record_if_due(r, s);
  switch (r.phase) {
    case ArpcPhase::kRepulsionLeg:
      return arpc_repulsion_leg(r, s);
    case ArpcPhase::kSpiral:
      if (decision(s)) arpc_spiralling(r, s);
      return;
    case ArpcPhase::kCpfa:
      break;
  }
  switch (r.cpfa.state) {
    case CpfaState::kDeparting:
      cpfa_departing(r.cpfa, s.cpfa());
      break;
    case CpfaState::kSearching:
      if (decision(s)) arpc_searching(r, s);
      break;
    case CpfaState::kReturning:
      arpc_returning(r, s, nest);
      break;
    case CpfaState::kSurveying:
      cpfa_surveying(r.cpfa, s.cpfa());
      break;
  }
}

}  // namespace sf
