#pragma once
// CPFA (Hecker & Moses 2015) as CPFA-ARGoS runs it: the controller for a whole swarm
// (per-robot memory in one vector) and its nest component, the pheromone list.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "controllers/cpfa/cpfa_robot.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"

namespace sf {

class CpfaNest {
 public:
  explicit CpfaNest(const SimConfig& config)
      : pheromones_(config.cpfa.rate_pheromone_decay, config.cpfa.pheromone_threshold) {}
  /// Pheromone decay on half-second ticks, before the robots act (CPFA loop-function PreStep).
  void pre_step(const TickClock& clock) {
    if (clock.decision_tick()) pheromones_.decay(clock.time_s);
  }
  void post_step(const TickClock&) {}
  PheromoneList& pheromones() { return pheromones_; }
  const PheromoneList& pheromones() const { return pheromones_; }
  void fill_snapshot(Snapshot& snapshot) const;
  void append_extras(std::vector<std::pair<std::string, double>>& extras) const;

 private:
  PheromoneList pheromones_;
};

/// Per-run constants shared by CPFA-derived controllers.
CpfaConstants make_cpfa_constants(const SimConfig& config);
/// One CpfaRobot per robot, each with its own random stream.
std::vector<CpfaRobot> make_cpfa_robots(const SimConfig& config, std::int64_t robots);

class CpfaController {
 public:
  using Nest = CpfaNest;
  CpfaController(const SimConfig& config, std::int64_t robots);

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  /// True when step would do nothing: SEARCHING, and DEPARTING to a random point
  /// (uninformed), act on half-second ticks only.
  bool idle(std::uint32_t robot, const TickClock& clock) const {
    const CpfaRobot& r = robots_[robot];
    const bool half_second_only =
        (r.state == CpfaState::kSearching) | ((r.state == CpfaState::kDeparting) & !r.informed);
    return half_second_only & !clock.decision_tick();
  }
  std::uint8_t state_index(std::uint32_t robot) const {
    return static_cast<std::uint8_t>(robots_[robot].state);
  }
  static std::span<const std::string_view> state_names() { return kCpfaStateNames; }
  void fill_snapshot(Snapshot&) const {}
  void append_extras(std::vector<std::pair<std::string, double>>& extras) const;
  const CpfaRobot& robot(std::uint32_t i) const { return robots_[i]; }

 private:
  CpfaConstants constants_;
  std::vector<CpfaRobot> robots_;
};

/// Dispatches one tick of CPFA's state machine (SEARCHING only on half-second ticks).
void cpfa_state_step(CpfaRobot& r, const CpfaStep& s, PheromoneList* pheromones);

}  // namespace sf
