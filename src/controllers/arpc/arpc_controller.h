#pragma once
// ARPC (adaptive repulsive-pheromone clustering) for a whole swarm: per-robot memory in one
// vector, the nest component in arpc_nest.h. Paper §4–5 by default; arpc.variant =
// "authors-code" runs the behaviour of the authors' newest ARGoS code (docs/fidelity.md).
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controllers/arpc/arpc_nest.h"
#include "controllers/arpc/arpc_robot.h"
#include "controllers/arpc/arpc_settings.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"

namespace sf {

class ArpcController {
 public:
  using Nest = ArpcNest;
  ArpcController(const SimConfig& config, std::int64_t robots);
  ArpcController(const ArpcController&) = delete;
  ArpcController& operator=(const ArpcController&) = delete;

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  /// Field reports of the tick (exhausted mission spirals), handed to the nest after the
  /// robots acted: the authors' robots tell the loop functions from anywhere.
  void deliver_field_reports(Nest& nest);

  std::uint8_t state_index(std::uint32_t robot) const { return robots_[robot].state_index(); }
  static std::span<const std::string_view> state_names() { return kArpcStateNames; }
  /// Recorded, not yet reported points of every robot (yellow in the paper's Fig. 2).
  void fill_snapshot(Snapshot& snapshot) const;
  /// Trips by kind with CPFA's names ("site_fidelity_trips", "pheromone_trips",
  /// "random_trips", plus "pheromones_laid", "give_ups"), then "repulsion_trips",
  /// "arpc_lost_resource_events" and "arpc_lost_trips".
  void append_extras(std::vector<std::pair<std::string, double>>& extras) const;
  const ArpcRobot& robot(std::uint32_t i) const { return robots_[i]; }
  const ArpcSettings& settings() const { return settings_; }

 private:
  ArpcSettings settings_;
  ArpcConstants constants_;
  std::vector<ArpcRobot> robots_;
  std::vector<std::uint32_t> radio_;
};

}  // namespace sf
