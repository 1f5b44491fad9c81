#pragma once
// Effective ARPC settings: ArpcParams with every variant knob resolved ("auto" / -1 replaced
// by the value of the chosen variant) and derived per-run values (tau in metres, periods in
// ticks, the cluster map's parameters).
#include <cstdint>
#include <optional>
#include <string>

#include "clustering/cluster_map.h"
#include "controllers/arpc/arpc_params.h"
#include "controllers/controller.h"

namespace sf {

/// The authors' code hard-codes eps = 0.4 m (a62101ff loop functions).
inline constexpr double kAuthorsEps_m = 0.4;
/// The authors' 120 s warm-up of the repulsion-target probability.
inline constexpr double kAuthorsRepulsionRamp_s = 120.0;
/// The authors' low-cluster mission timeout.
inline constexpr double kAuthorsMissionTimeout_s = 600.0;
/// The authors' lost-resource rule: the spiral starts after more than 5 informed steps.
inline constexpr std::int64_t kAuthorsSpiralDelaySteps = 6;

struct ArpcSettings {
  ArpcVariant variant = ArpcVariant::kPaper;
  double alpha_m = 0.75;
  std::int64_t record_period_ticks = 32;  ///< rho in ticks (>= 1)
  bool bounded_memory = true;
  std::int64_t lambda = 50;
  double full_memory_return_factor = 1.0 / 0.7;
  double tau_m = 0.98;  ///< spiral radius and forced-cluster radius
  ClusterMapParams map;
  std::int64_t update_period_ticks = 80;
  std::int64_t candidates = 1000;
  double forage_half_m = 6.915;   ///< candidates and wall targets lie in [-h, h]^2
  double repulsion_ramp_s = 0.0;  ///< 0 = the repulsion target is always tried
  bool empty_map_repulsion = false;
  bool delete_worst_cluster = false;
  bool forced_clusters = false;
  double mission_timeout_s = 0.0;  ///< 0 = none
  bool stale_mission_cluster = false;
  bool archimedean_spiral = false;
  double spiral_gap_m = 0.26;
  double spiral_step_rad = 0.3;
  double spiral_growth_m_per_rad = 0.01;
  double lost_spiral_growth_m_per_rad = 0.05;
  std::int64_t spiral_delay_steps = 0;
  bool spiral_give_up = false;
  bool wall_targets_after_spiral = false;
  std::int64_t wall_target_tries = 50;
  bool informed_lost_spiral = false;
  bool start_searching = false;
  bool survey = true;
  bool stop_on_pickup = true;
  bool lost_persists = false;
};

/// Resolves the ARPC parameters against the run (arena, tick rate). Throws
/// std::invalid_argument with arpc_params_problem()'s message if they are inconsistent.
ArpcSettings resolve_arpc_settings(const ControllerContext& context, const ArpcParams& params);

/// std::nullopt when the ARPC parameters are consistent; otherwise "key 'arpc.x': reason"
/// (sentinels other than -1 below zero, eps of 0).
std::optional<std::string> arpc_params_problem(const ArpcParams& params);

}  // namespace sf
