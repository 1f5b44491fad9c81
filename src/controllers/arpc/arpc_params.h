#pragma once
// ARPC parameters (paper §4–5; the authors' code, arpc-reference.md §1). Owned by the ARPC
// controller; see docs/fidelity.md "ARPC".
//
// Variants are parameter sets. `variant` chooses the defaults of every knob that differs
// between the paper and the authors' code; each such knob also accepts an explicit value that
// overrides the variant. A knob left at "auto" (choices) or -1 (numbers) follows the variant;
// resolve_arpc_settings() (arpc_settings.h) turns the parameters into effective values. Knobs
// that do not differ between the variants are plain values.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/fields.h"

namespace sf {

enum class ArpcVariant { kPaper, kAuthorsCode };
inline constexpr std::array<std::string_view, 2> kArpcVariantNames = {"paper", "authors-code"};

/// A binary variant knob: follow the variant, or force it off / on.
enum class ArpcSwitch { kAuto, kOff, kOn };
inline constexpr std::array<std::string_view, 3> kArpcSwitchNames = {"auto", "off", "on"};

enum class ArpcMemory { kAuto, kRingBuffer, kUnbounded };
inline constexpr std::array<std::string_view, 3> kArpcMemoryNames = {"auto", "ring-buffer",
                                                                     "unbounded"};
enum class ArpcMergeRule { kAuto, kEquation1, kAuthorsCode };
inline constexpr std::array<std::string_view, 3> kArpcMergeRuleNames = {"auto", "equation1",
                                                                        "authors-code"};
enum class ArpcOverlapRule { kAuto, kIntersect, kCentreInsideSlack };
inline constexpr std::array<std::string_view, 3> kArpcOverlapRuleNames = {"auto", "intersect",
                                                                          "centre-inside-slack"};
enum class ArpcAbsorbReach { kAuto, kRadius, kRadiusPlusSlack };
inline constexpr std::array<std::string_view, 3> kArpcAbsorbReachNames = {"auto", "radius",
                                                                          "radius-plus-slack"};
/// Departure when the map has no cluster yet.
enum class ArpcEmptyMap { kAuto, kUninformed, kRepulsion };
inline constexpr std::array<std::string_view, 3> kArpcEmptyMapNames = {"auto", "uninformed",
                                                                       "repulsion"};
/// Departure when none of the candidates is outside every cluster.
enum class ArpcNoFreeCandidate { kAuto, kUninformed, kDeleteWorst };
inline constexpr std::array<std::string_view, 3> kArpcNoFreeCandidateNames = {"auto", "uninformed",
                                                                              "delete-worst"};
enum class ArpcSpiralShape { kAuto, kSquare, kArchimedean };
inline constexpr std::array<std::string_view, 3> kArpcSpiralShapeNames = {"auto", "square",
                                                                          "archimedean"};
enum class ArpcAfterSpiral { kAuto, kRandomWalk, kWallTargets };
inline constexpr std::array<std::string_view, 3> kArpcAfterSpiralNames = {"auto", "random-walk",
                                                                          "wall-targets"};
enum class ArpcStartState { kAuto, kDeparting, kSearching };
inline constexpr std::array<std::string_view, 3> kArpcStartStateNames = {"auto", "departing",
                                                                         "searching"};

struct ArpcParams {
  ArpcVariant variant = ArpcVariant::kPaper;
  // Shared by both variants.
  double alpha_m = 0.75;     ///< alpha: minimum distance between the recorded points of one trip
  double rho_s = 2.0;        ///< rho: recording period
  std::int64_t lambda = 50;  ///< lambda: robot memory capacity (points) when it is a ring buffer
  double tau_area_fraction = 0.005;  ///< tau = fraction x arena area (m^2) read as metres
  /// Merge threshold of Equation 1 as a fraction of the arena area; -1 = same as tau (§5).
  double merge_tau_area_fraction = -1.0;
  double eps_offset_m = 0.001;     ///< c in eps = alpha + c
  double update_period_s = 5.0;    ///< cluster-map update period at the nest
  std::int64_t candidates = 1000;  ///< uniform candidate targets drawn per repulsion choice
  /// With a full memory, p_r is multiplied by this (the authors' intended rule p_r / 0.7).
  double full_memory_return_factor = 1.0 / 0.7;
  double spiral_gap_m = 0.26;             ///< square spiral: track spacing (2 x detection radius)
  double spiral_step_rad = 0.3;           ///< Archimedean spiral: angle between waypoints
  double spiral_growth_m_per_rad = 0.01;  ///< Archimedean spiral: radius per radian
  double lost_spiral_growth_m_per_rad = 0.05;  ///< growth after a lost-resource spiral
  double authors_point_radius_m = 0.4;         ///< rp of the authors' merge rule (their pi * 0.16)
  std::int64_t wall_target_tries = 50;  ///< wall-targets: draws >= 2 alpha from this trip's points
  // Variant knobs: "auto" / -1 follow `variant` (paper value / authors'-code value).
  ArpcMemory memory = ArpcMemory::kAuto;                  ///< ring-buffer / unbounded
  double eps_m = -1.0;                                    ///< alpha + c / 0.4 m
  ArpcMergeRule merge_rule = ArpcMergeRule::kAuto;        ///< equation1 / authors-code
  ArpcOverlapRule overlap_rule = ArpcOverlapRule::kAuto;  ///< intersect / centre-inside-slack
  ArpcAbsorbReach absorb_reach = ArpcAbsorbReach::kAuto;  ///< radius / radius-plus-slack
  double repulsion_ramp_s = -1.0;                         ///< 0 (always) / 120 s
  ArpcEmptyMap empty_map = ArpcEmptyMap::kAuto;           ///< uninformed / repulsion
  ArpcNoFreeCandidate no_free_candidate =
      ArpcNoFreeCandidate::kAuto;                         ///< uninformed / delete-worst
  ArpcSwitch forced_clusters = ArpcSwitch::kAuto;         ///< off / on
  double mission_timeout_s = -1.0;                        ///< 0 (none) / 600 s
  ArpcSwitch stale_mission_cluster = ArpcSwitch::kAuto;   ///< off / on
  ArpcSpiralShape spiral = ArpcSpiralShape::kAuto;        ///< square / archimedean
  std::int64_t spiral_delay_steps = -1;                   ///< 0 / 6 informed steps
  ArpcSwitch spiral_give_up = ArpcSwitch::kAuto;          ///< off / on
  ArpcAfterSpiral after_spiral = ArpcAfterSpiral::kAuto;  ///< random-walk / wall-targets
  ArpcSwitch informed_lost_spiral = ArpcSwitch::kAuto;    ///< off / on
  ArpcStartState start_state = ArpcStartState::kAuto;     ///< departing / searching
  ArpcSwitch survey = ArpcSwitch::kAuto;                  ///< on / off
  ArpcSwitch stop_on_pickup = ArpcSwitch::kAuto;          ///< on / on
  ArpcSwitch lost_persists = ArpcSwitch::kAuto;           ///< off / on

  /// The key that picks one of the algorithm's variants: like swarm.algorithm, it does not
  /// enter a sweep cell's seed (all variants of a replicate see the same layout).
  static constexpr std::string_view kVariantKey = "variant";

  void visit_fields(FieldVisitor& v);
  /// std::nullopt when the values are consistent, whatever the algorithm of the run
  /// (arpc_params_problem, arpc_settings.h).
  std::optional<std::string> problem() const;
};

inline void ArpcParams::visit_fields(FieldVisitor& v) {
  visit_enum(v, "variant", variant, kArpcVariantNames,
             "paper (ARPC paper §4-5) or authors-code (their newest ARGoS code); sets the "
             "defaults of every knob left at auto / -1");
  v.real("alpha_m", alpha_m, {0.001, 100.0, true}, "m", "alpha: min spacing of recorded points");
  v.real("rho_s", rho_s, {0.0625, 3600.0}, "s", "rho: recording period");
  v.integer("lambda", lambda, {1, 1'000'000}, "lambda: robot memory capacity (ring buffer)");
  v.real("tau_area_fraction", tau_area_fraction, {0.0, 1.0, true}, "",
         "tau = this x arena area, in m: spiral radius and merge threshold (paper §5: 0.005)");
  v.real("merge_tau_area_fraction", merge_tau_area_fraction, {-1.0, 1.0}, "",
         "Equation 1 threshold as a fraction of the arena area; -1 = tau_area_fraction "
         "(§4 says 0.01)");
  v.real("eps_offset_m", eps_offset_m, {0.0, 10.0}, "m", "c: eps = alpha + c (paper variant)");
  v.real("update_period_s", update_period_s, {0.0625, 3600.0}, "s",
         "cluster-map update period at the nest");
  v.integer("candidates", candidates, {1, 1'000'000},
            "uniform candidate targets drawn per repulsion choice");
  v.real("full_memory_return_factor", full_memory_return_factor, {1.0, 1.0e6}, "",
         "p_r is multiplied by this while the memory holds lambda points");
  v.real("spiral_gap_m", spiral_gap_m, {0.01, 100.0, true}, "m", "square spiral track spacing");
  v.real("spiral_step_rad", spiral_step_rad, {0.001, 6.3, true}, "rad",
         "Archimedean spiral: angle between waypoints");
  v.real("spiral_growth_m_per_rad", spiral_growth_m_per_rad, {0.0001, 10.0, true}, "m/rad",
         "Archimedean spiral: radius gained per radian");
  v.real("lost_spiral_growth_m_per_rad", lost_spiral_growth_m_per_rad, {0.0001, 10.0, true},
         "m/rad", "Archimedean growth after a lost-resource spiral (kept by the robot)");
  v.real("authors_point_radius_m", authors_point_radius_m, {0.0, 100.0}, "m",
         "rp of the authors' merge rule");
  v.integer("wall_target_tries", wall_target_tries, {1, 1'000'000},
            "wall-targets: draws for a wall point >= 2 alpha from this trip's points");
  visit_enum(v, "memory", memory, kArpcMemoryNames,
             "robot memory: ring-buffer of lambda points (paper) or unbounded (authors-code)");
  v.real("eps_m", eps_m, {-1.0, 100.0}, "m",
         "DBSCAN eps; -1 = variant (paper alpha + c, authors-code 0.4)");
  visit_enum(v, "merge_rule", merge_rule, kArpcMergeRuleNames,
             "cluster merge test: equation1 (paper) or authors-code");
  visit_enum(v, "overlap_rule", overlap_rule, kArpcOverlapRuleNames,
             "when clusters overlap: intersect (paper) or centre-inside-slack (authors-code)");
  visit_enum(v, "absorb_reach", absorb_reach, kArpcAbsorbReachNames,
             "step 1 absorbs within radius (paper) or radius + slack (authors-code)");
  v.real("repulsion_ramp_s", repulsion_ramp_s, {-1.0, 1.0e7}, "s",
         "repulsion target chosen with prob. min(1, t/ramp); 0 = always; -1 = variant (0 / 120)");
  visit_enum(v, "empty_map", empty_map, kArpcEmptyMapNames,
             "map without clusters: uninformed departure (paper) or repulsion (authors-code)");
  visit_enum(v, "no_free_candidate", no_free_candidate, kArpcNoFreeCandidateNames,
             "no free candidate: uninformed (paper) or delete-worst cluster and retry "
             "(authors-code)");
  visit_enum(v, "forced_clusters", forced_clusters, kArpcSwitchNames,
             "radius-tau cluster at a failed repulsion target (authors-code: on)");
  v.real("mission_timeout_s", mission_timeout_s, {-1.0, 1.0e7}, "s",
         "repulsion mission timeout (forced cluster); 0 = none; -1 = variant (0 / 600)");
  visit_enum(v, "stale_mission_cluster", stale_mission_cluster, kArpcSwitchNames,
             "authors' bug: resolving a timed-out mission adds a forced cluster at the nest");
  visit_enum(v, "spiral", spiral, kArpcSpiralShapeNames,
             "spiral at a repulsion target: square (paper) or archimedean (authors-code)");
  v.integer("spiral_delay_steps", spiral_delay_steps, {-1, 1'000'000},
            "informed steps before the spiral starts; -1 = variant (0 / 6)");
  visit_enum(v, "spiral_give_up", spiral_give_up, kArpcSwitchNames,
             "p_r give-up at spiral waypoints (authors-code: on)");
  visit_enum(v, "after_spiral", after_spiral, kArpcAfterSpiralNames,
             "after an exhausted spiral: random-walk (paper) or wall-targets (authors-code)");
  visit_enum(v, "informed_lost_spiral", informed_lost_spiral, kArpcSwitchNames,
             "spiral after 6 fruitless informed steps on CPFA trips (authors-code: on)");
  visit_enum(v, "start_state", start_state, kArpcStartStateNames,
             "robots start departing to the nest (paper, CPFA) or searching (authors-code)");
  visit_enum(v, "survey", survey, kArpcSwitchNames,
             "CPFA survey after a pickup (paper: on; authors-code: off)");
  visit_enum(v, "stop_on_pickup", stop_on_pickup, kArpcSwitchNames,
             "a pickup stops the robot (cancels the running drive and the queue) before it "
             "heads home (paper and authors-code: on)");
  visit_enum(v, "lost_persists", lost_persists, kArpcSwitchNames,
             "the lost-resource flag survives the nest: later site-fidelity, pheromone and "
             "random trips sweep wall targets (authors-code: on)");
}

}  // namespace sf
