#pragma once
// ARPC (adaptive repulsive-pheromone clustering) for a whole swarm: per-robot memory in one
// vector, the nest component in arpc_nest.h. Paper §4–5 by default; arpc.variant =
// "authors-code" runs the behaviour of the authors' newest ARGoS code (docs/fidelity.md).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "controllers/arpc/arpc_nest.h"
#include "controllers/arpc/arpc_params.h"
#include "controllers/arpc/arpc_robot.h"
#include "controllers/arpc/arpc_settings.h"
#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_params.h"
#include "core/layers.h"

namespace sf {

class ArpcController {
 public:
  using Params = std::tuple<CpfaParams, ArpcParams>;
  using Nest = ArpcNest;
  ArpcController(const ControllerContext& context, const CpfaParams& cpfa, const ArpcParams& arpc);
  ArpcController(const ArpcController&) = delete;
  ArpcController& operator=(const ArpcController&) = delete;
  /// The nest with the settings resolved once, here.
  Nest make_nest(const ControllerContext& context) const {
    return Nest(context, settings_, *constants_.cpfa.params);
  }

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  /// Field reports of the tick (exhausted mission spirals), handed to the nest after the
  /// robots acted: the authors' robots tell the loop functions from anywhere.
  void deliver_field_reports(Nest& nest);

  std::uint8_t state_index(std::uint32_t robot) const { return robots_[robot].state_index(); }
  static std::span<const std::string_view> state_names() { return kArpcStates.names(); }
  static std::span<const LayerSpec> layers() { return kArpcLayers; }
  /// Recorded, not yet reported points of every robot, tagged with the robot (kArpcRepulsive).
  void fill_layers(Layers& layers) const;
  /// Trips by kind with CPFA's names ("site_fidelity_trips", "pheromone_trips",
  /// "random_trips", plus "pheromones_laid", "give_ups"), then "repulsion_trips",
  /// "arpc_lost_resource_events" and "arpc_lost_trips".
  void append_extras(Extras& extras) const;
  const ArpcRobot& robot(std::uint32_t i) const { return robots_[i]; }

  /// The recorded points' memory at the robots and in the map, and the work of checking and
  /// clustering them, from the most points a robot can record (one per record period and one
  /// per alpha of travel). Zero when the parameters are inconsistent (ArpcParams::problem).
  static RunCost cost(const RunBudget& budget, const CpfaParams& cpfa, const ArpcParams& arpc);
  /// That work beyond what one run may take.
  static std::optional<std::string> problem(const RunBudget& budget, const CpfaParams& cpfa,
                                            const ArpcParams& arpc);

 private:
  ArpcSettings settings_;
  ArpcConstants constants_;
  std::vector<ArpcRobot> robots_;
  std::vector<std::uint32_t> radio_;
};
static_assert(Controller<ArpcController>);

}  // namespace sf
