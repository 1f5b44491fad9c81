#pragma once
// CPFA (Hecker & Moses 2015) as CPFA-ARGoS runs it: the controller for a whole swarm
// (per-robot memory in one vector) and its nest component, the pheromone list.
#include <array>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_params.h"
#include "controllers/cpfa/cpfa_robot.h"
#include "core/layers.h"

namespace sf {

/// The pheromone waypoints at the nest, as the viewer shows them (GPFA and ARPC show them too).
inline constexpr LayerSpec kPheromoneLayer{"pheromones", "CPFA pheromones", LayerKind::kWaypoints,
                                           "#1f6fd1", ""};
inline constexpr std::array<LayerSpec, 1> kCpfaLayers = {kPheromoneLayer};

class CpfaNest {
 public:
  explicit CpfaNest(const CpfaParams& params)
      : pheromones_(params.rate_pheromone_decay, params.pheromone_threshold) {}
  /// Pheromone decay on half-second ticks, before the robots act (CPFA loop-function PreStep).
  void pre_step(const TickClock& clock) {
    if (clock.decision_tick()) pheromones_.decay(clock.time_s);
  }
  void post_step(const TickClock&) {}
  PheromoneList& pheromones() { return pheromones_; }
  void fill_layers(Layers& layers) const { fill_pheromones(layers[0]); }
  /// The pheromones as a kPheromoneLayer.
  void fill_pheromones(Layer& layer) const;
  void append_extras(Extras& extras) const;

 private:
  PheromoneList pheromones_;
};

/// Per-run constants shared by CPFA-derived controllers.
CpfaConstants make_cpfa_constants(const ControllerContext& context, const CpfaParams& params);
/// One CpfaRobot per robot of the run, each with its own random stream.
std::vector<CpfaRobot> make_cpfa_robots(const ControllerContext& context);

class CpfaController {
 public:
  using Params = std::tuple<CpfaParams>;
  using Nest = CpfaNest;
  CpfaController(const ControllerContext& context, const CpfaParams& params);
  Nest make_nest(const ControllerContext&) const { return Nest(*constants_.params); }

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
  static std::span<const LayerSpec> layers() { return kCpfaLayers; }
  void append_extras(Extras& extras) const;
  const CpfaRobot& robot(std::uint32_t i) const { return robots_[i]; }

 private:
  CpfaConstants constants_;
  std::vector<CpfaRobot> robots_;
};
static_assert(Controller<CpfaController>);

/// Dispatches one tick of CPFA's state machine (SEARCHING only on half-second ticks).
void cpfa_state_step(CpfaRobot& r, const CpfaStep& s, PheromoneList* pheromones);

}  // namespace sf
