#pragma once
// CPFA's per-robot state machine as free functions on plain per-robot memory, so that GPFA
// and ARPC reuse the states they share with CPFA and replace only what differs (the
// uninformed departure, recording). Behaviour: CPFA-ARGoS master, cpfa-argos.md §1.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_params.h"
#include "controllers/cpfa/pheromone_list.h"
#include "core/rng.h"
#include "core/vec2.h"

namespace sf {

enum class CpfaState : std::uint8_t { kDeparting, kSearching, kReturning, kSurveying };
inline constexpr std::array<std::string_view, 4> kCpfaStateNames = {"departing", "searching",
                                                                    "returning", "surveying"};

/// Telemetry of one robot's trips, summed over the swarm into the run's extras. The names and
/// the places they are counted match the instrumented CPFA-ARGoS runs (data/argos/README.md).
struct CpfaCounters {
  std::int32_t site_fidelity_trips = 0;  ///< departures to the robot's own last find
  std::int32_t pheromone_trips = 0;      ///< departures following a pheromone
  std::int32_t random_trips = 0;         ///< uninformed departures chosen at the nest
  std::int32_t pheromones_laid = 0;
  std::int32_t give_ups = 0;  ///< searches abandoned (p_r)

  CpfaCounters& operator+=(const CpfaCounters& o) {
    site_fidelity_trips += o.site_fidelity_trips;
    pheromone_trips += o.pheromone_trips;
    random_trips += o.random_trips;
    pheromones_laid += o.pheromones_laid;
    give_ups += o.give_ups;
    return *this;
  }
};

struct CpfaRobot {
  CpfaState state = CpfaState::kDeparting;
  bool informed = false;  ///< trip to a remembered site or pheromone; persists across trips
  bool holding_food = false;
  bool using_site_fidelity = false;
  bool update_fidelity = false;        ///< last trip ended with a pickup
  Vec2 site_fidelity{1000.0, 1000.0};  ///< robot position at the last pickup
  std::int64_t resource_density = 0;   ///< k: resources seen around the last pickup
  std::int64_t search_time = 0;        ///< informed-search steps taken
  int survey_count = 0;
  CpfaCounters counters;
  Rng rng;
};

/// Values derived once per run from the parameters.
struct CpfaConstants {
  const CpfaParams* params = nullptr;
  double omega_rad = 0.0;            ///< uninformed turn sigma
  double forage_half_m = 0.0;        ///< random departures aim at this square's edge
  double target_tolerance_m = 0.05;  ///< TargetDistanceTolerance
  double angle_tolerance_rad = 0.1;  ///< TargetAngleTolerance (survey alignment)
};

/// One call's inputs and outputs.
struct CpfaStep {
  const CpfaConstants& k;
  const Perception& in;
  Command& out;
};

inline constexpr Vec2 kNestCentre{0.0, 0.0};

void cpfa_departing(CpfaRobot& r, const CpfaStep& s);
/// Runs only on half-second ticks (the caller gates it).
void cpfa_searching(CpfaRobot& r, const CpfaStep& s);
void cpfa_surveying(CpfaRobot& r, const CpfaStep& s);
/// Outside the nest: keep heading home. Inside: deliver, maybe lay a pheromone, then choose
/// the next trip with CPFA's rule (site fidelity, pheromone, random boundary point).
void cpfa_returning(CpfaRobot& r, const CpfaStep& s, PheromoneList* pheromones);

// Building blocks shared with GPFA and ARPC.
/// Picks up the first resource within reach, if any; returns true on a pickup.
bool cpfa_try_pickup(CpfaRobot& r, const CpfaStep& s);
/// True if the current search target counts as reached (with the 0.224 m quirk if enabled).
bool cpfa_search_target_reached(const CpfaStep& s);
/// Gives up the search: head home, forget the site.
void cpfa_give_up(CpfaRobot& r, const CpfaStep& s);
/// One correlated-random-walk step (uninformed) or decaying-sigma step (informed).
void cpfa_uninformed_step(CpfaRobot& r, const CpfaStep& s);
void cpfa_informed_step(CpfaRobot& r, const CpfaStep& s);
/// Delivers the carried resource and lays a pheromone with probability P(k; lambda_lp).
void cpfa_deliver(CpfaRobot& r, const CpfaStep& s, PheromoneList& pheromones);
/// Site fidelity (P(k; lambda_sf)) or a pheromone; false if neither was chosen.
bool cpfa_informed_departure(CpfaRobot& r, const CpfaStep& s, const PheromoneList& pheromones);
/// Head for a uniform point on the edge of the forage square, uninformed.
void cpfa_random_departure(CpfaRobot& r, const CpfaStep& s);
/// Enters DEPARTING after the trip choice.
void cpfa_leave_nest(CpfaRobot& r);

/// Appends the counters as "site_fidelity_trips", "pheromone_trips", "random_trips",
/// "pheromones_laid" and "give_ups".
void append_cpfa_counters(const CpfaCounters& total,
                          std::vector<std::pair<std::string, double>>& extras);

}  // namespace sf
