#include "controllers/arpc/arpc_settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sf {

namespace {

/// The value of a knob: its explicit choice, or the variant's when left at auto (index 0).
template <class Enum>
Enum pick(Enum knob, bool authors, Enum paper_value, Enum authors_value) {
  if (static_cast<int>(knob) != 0) return knob;
  return authors ? authors_value : paper_value;
}

bool pick_switch(ArpcSwitch knob, bool authors, bool paper_value, bool authors_value) {
  if (knob == ArpcSwitch::kAuto) return authors ? authors_value : paper_value;
  return knob == ArpcSwitch::kOn;
}

double pick_real(double knob, bool authors, double paper_value, double authors_value) {
  if (knob >= 0.0) return knob;
  return authors ? authors_value : paper_value;
}

std::int64_t ticks_of(double seconds, std::int64_t ticks_per_second) {
  const auto ticks = std::llround(seconds * static_cast<double>(ticks_per_second));
  return std::max<std::int64_t>(1, ticks);
}

ClusterMapParams map_params(const ArpcParams& p, bool authors, double area_m2) {
  ClusterMapParams m;
  m.alpha_m = p.alpha_m;
  const double eps_m = pick_real(p.eps_m, authors, p.alpha_m + p.eps_offset_m, kAuthorsEps_m);
  m.eps_offset_m = eps_m - p.alpha_m;  // the map keeps eps as alpha + offset
  m.growth_slack_m = -1.0;             // growthSlack <- eps, in both variants
  m.min_pts = 2;
  const double merge_fraction =
      p.merge_tau_area_fraction < 0.0 ? p.tau_area_fraction : p.merge_tau_area_fraction;
  m.tau = merge_fraction * area_m2;
  const auto merge =
      pick(p.merge_rule, authors, ArpcMergeRule::kEquation1, ArpcMergeRule::kAuthorsCode);
  m.merge_rule =
      merge == ArpcMergeRule::kAuthorsCode ? MergeRule::kAuthorsCode : MergeRule::kPaperEquation1;
  const auto overlap = pick(p.overlap_rule, authors, ArpcOverlapRule::kIntersect,
                            ArpcOverlapRule::kCentreInsideSlack);
  m.overlap_rule = overlap == ArpcOverlapRule::kCentreInsideSlack ? OverlapRule::kCentreInsideSlack
                                                                  : OverlapRule::kCirclesIntersect;
  m.authors_point_radius_m = p.authors_point_radius_m;
  m.absorb_within_slack =
      pick(p.absorb_reach, authors, ArpcAbsorbReach::kRadius, ArpcAbsorbReach::kRadiusPlusSlack) ==
      ArpcAbsorbReach::kRadiusPlusSlack;
  return m;
}

void resolve_robot_knobs(const ArpcParams& p, bool authors, ArpcSettings& s) {
  s.bounded_memory = pick(p.memory, authors, ArpcMemory::kRingBuffer, ArpcMemory::kUnbounded) ==
                     ArpcMemory::kRingBuffer;
  s.repulsion_ramp_s = pick_real(p.repulsion_ramp_s, authors, 0.0, kAuthorsRepulsionRamp_s);
  s.empty_map_repulsion = pick(p.empty_map, authors, ArpcEmptyMap::kUninformed,
                               ArpcEmptyMap::kRepulsion) == ArpcEmptyMap::kRepulsion;
  s.delete_worst_cluster =
      pick(p.no_free_candidate, authors, ArpcNoFreeCandidate::kUninformed,
           ArpcNoFreeCandidate::kDeleteWorst) == ArpcNoFreeCandidate::kDeleteWorst;
  s.forced_clusters = pick_switch(p.forced_clusters, authors, false, true);
  s.mission_timeout_s = pick_real(p.mission_timeout_s, authors, 0.0, kAuthorsMissionTimeout_s);
  s.stale_mission_cluster = pick_switch(p.stale_mission_cluster, authors, false, true);
  s.archimedean_spiral = pick(p.spiral, authors, ArpcSpiralShape::kSquare,
                              ArpcSpiralShape::kArchimedean) == ArpcSpiralShape::kArchimedean;
  s.spiral_delay_steps =
      p.spiral_delay_steps >= 0 ? p.spiral_delay_steps : (authors ? kAuthorsSpiralDelaySteps : 0);
  s.spiral_give_up = pick_switch(p.spiral_give_up, authors, false, true);
  s.wall_targets_after_spiral =
      pick(p.after_spiral, authors, ArpcAfterSpiral::kRandomWalk, ArpcAfterSpiral::kWallTargets) ==
      ArpcAfterSpiral::kWallTargets;
  s.informed_lost_spiral = pick_switch(p.informed_lost_spiral, authors, false, true);
  s.start_searching = pick(p.start_state, authors, ArpcStartState::kDeparting,
                           ArpcStartState::kSearching) == ArpcStartState::kSearching;
  s.survey = pick_switch(p.survey, authors, true, false);
  s.stop_on_pickup = pick_switch(p.stop_on_pickup, authors, true, true);
  s.lost_persists = pick_switch(p.lost_persists, authors, false, true);
}

}  // namespace

std::optional<std::string> arpc_params_problem(const ArpcParams& p) {
  auto sentinel_bad = [](double v) { return v < 0.0 && v != -1.0; };
  if (sentinel_bad(p.eps_m) || p.eps_m == 0.0)
    return "key 'arpc.eps_m': expected -1 (from the variant) or a real > 0 m";
  if (sentinel_bad(p.merge_tau_area_fraction) || p.merge_tau_area_fraction == 0.0)
    return "key 'arpc.merge_tau_area_fraction': expected -1 (same as tau) or a real in (0, 1]";
  if (sentinel_bad(p.repulsion_ramp_s))
    return "key 'arpc.repulsion_ramp_s': expected -1 (from the variant), 0 (none) or a real > 0 s";
  if (sentinel_bad(p.mission_timeout_s))
    return "key 'arpc.mission_timeout_s': expected -1 (from the variant), 0 (none) or a real > 0 s";
  return std::nullopt;
}

std::optional<std::string> ArpcParams::problem() const { return arpc_params_problem(*this); }

ArpcSettings resolve_arpc_settings(const ControllerContext& context, const ArpcParams& p) {
  if (auto problem = arpc_params_problem(p)) throw std::invalid_argument(*problem);
  const bool authors = p.variant == ArpcVariant::kAuthorsCode;
  const double area_m2 = context.arena_size_m * context.arena_size_m;
  const std::int64_t tps = context.ticks_per_second;
  ArpcSettings s;
  s.variant = p.variant;
  s.alpha_m = p.alpha_m;
  s.record_period_ticks = ticks_of(p.rho_s, tps);
  s.lambda = p.lambda;
  s.full_memory_return_factor = p.full_memory_return_factor;
  s.tau_m = p.tau_area_fraction * area_m2;
  s.map = map_params(p, authors, area_m2);
  s.update_period_ticks = ticks_of(p.update_period_s, tps);
  s.candidates = p.candidates;
  s.forage_half_m = context.forage_half_m;
  s.spiral_gap_m = p.spiral_gap_m;
  s.spiral_step_rad = p.spiral_step_rad;
  s.spiral_growth_m_per_rad = p.spiral_growth_m_per_rad;
  s.lost_spiral_growth_m_per_rad = p.lost_spiral_growth_m_per_rad;
  s.wall_target_tries = p.wall_target_tries;
  resolve_robot_knobs(p, authors, s);
  return s;
}

}  // namespace sf
