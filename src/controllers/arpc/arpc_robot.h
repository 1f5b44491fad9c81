#pragma once
// ARPC's per-robot state machine: CPFA's (reused through the cpfa_* building blocks) plus
// repulsive-pheromone recording, reporting at the nest, the repulsion-guided trip (outbound
// leg, spiral of radius tau, then random search) and the authors'-code variant's extras.
//
// A robot is in one phase: kCpfa (CPFA's four states, cpfa.state), kRepulsionLeg (driving to a
// repulsion target, scanning and recording) or kSpiral (spiral search, scanning and recording).
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "controllers/arpc/arpc_nest.h"
#include "controllers/arpc/arpc_settings.h"
#include "controllers/arpc/arpc_spiral.h"
#include "controllers/arpc/repulsive_memory.h"
#include "controllers/cpfa/cpfa_robot.h"
#include "controllers/cpfa/layered_states.h"

namespace sf {

enum class ArpcPhase : std::uint8_t { kCpfa, kRepulsionLeg, kSpiral };

/// Viewer state names: CPFA's four, then the two ARPC phases.
inline constexpr LayeredStates<ArpcPhase, ArpcPhase::kCpfa, 3> kArpcStates{
    {"departing", "searching", "returning", "surveying", "repulsion-leg", "spiralling"}};

/// ARPC's own trip telemetry (CPFA's trip kinds are in CpfaRobot::counters), summed over the
/// swarm into the run's extras.
struct ArpcCounters {
  std::int32_t repulsion_trips = 0;       ///< departures to a repulsion target
  std::int32_t lost_resource_events = 0;  ///< the lost-resource rule started a spiral
  std::int32_t lost_trips = 0;  ///< departures with the persisting lost flag set (sweep trips)

  ArpcCounters& operator+=(const ArpcCounters& o) {
    repulsion_trips += o.repulsion_trips;
    lost_resource_events += o.lost_resource_events;
    lost_trips += o.lost_trips;
    return *this;
  }
};

struct ArpcRobot {
  CpfaRobot cpfa;
  ArpcPhase phase = ArpcPhase::kCpfa;
  RepulsiveMemory memory;
  TripReport trip;               ///< outcome of the current trip, told to the nest on return
  bool awaiting_spiral = false;  ///< arrived at a repulsion target; informed steps before spiral
  bool mission_spiral = false;   ///< the running spiral is the repulsion target's
  /// Wall targets at every reached search target, before any informed or uninformed step:
  /// after an exhausted spiral (authors' code), or for a whole trip begun with `lost` set.
  bool wall_targets = false;
  /// The authors' isLostResource: set by the lost-resource rule (a spiral after fruitless
  /// informed steps); cleared by a give-up and by a repulsion trip, and, unless
  /// settings.lost_persists, at the nest.
  bool lost = false;
  bool start_pending = false;  ///< authors' start: first tick sets a wall target, searching
  ArpcCounters counters;
  Vec2 spiral_centre;
  ArpcSpiral spiral;
  double spiral_growth_m_per_rad = 0.01;  ///< authors: becomes the lost growth for good

  std::uint8_t state_index() const { return kArpcStates.index(phase, cpfa.state); }
};

struct ArpcConstants {
  CpfaConstants cpfa;
  const ArpcSettings* settings = nullptr;
};

/// One call's inputs and outputs. `radio` collects robots whose mission spiral was exhausted
/// (the authors' robots report that from the field).
struct ArpcStep {
  const ArpcConstants& k;
  const Perception& in;
  Command& out;
  std::uint32_t robot = 0;
  std::vector<std::uint32_t>* radio = nullptr;

  CpfaStep cpfa() const { return {k.cpfa, in, out}; }
  const ArpcSettings& settings() const { return *k.settings; }
};

/// A robot as the run starts (memory sized, authors' start flag).
ArpcRobot make_arpc_robot(CpfaRobot cpfa, const ArpcSettings& settings);

/// One tick: record if due, then the phase's or CPFA state's function.
void arpc_step(ArpcRobot& r, const ArpcStep& s, ArpcNest* nest);

// States and building blocks (exposed for tests).
/// Records the position on recording ticks while searching, spiralling or on the leg.
void arpc_record_if_due(ArpcRobot& r, const ArpcStep& s);
/// CPFA SEARCHING with the full-memory return rule, wall targets and the spiral hooks.
void arpc_searching(ArpcRobot& r, const ArpcStep& s);
void arpc_repulsion_leg(ArpcRobot& r, const ArpcStep& s);
void arpc_spiralling(ArpcRobot& r, const ArpcStep& s);
/// At the nest: report, deliver, choose the next trip. Outside: head home.
void arpc_returning(ArpcRobot& r, const ArpcStep& s, ArpcNest* nest);
/// p_r, raised while the memory is full.
double arpc_return_probability(const ArpcRobot& r, const ArpcStep& s);

}  // namespace sf
