#pragma once
// The fully resolved configuration of one run: every section's params struct with
// in-class defaults (= the paper's Experiment II setup with CPFA). A run is a pure
// function of this and its seed (run.seed). Parsing lives in config/.
//
// The sections: swarm, arena, resources, run, motion, noise, failures, then each algorithm's own
// section in registry order (sim/registry.h), held as a tuple: config.params<CpfaParams>().
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "controllers/controller.h"
#include "core/fields.h"
#include "motion/motion_params.h"
#include "motion/noise_params.h"
#include "sim/registry.h"
#include "world/failures.h"
#include "world/start_placement.h"
#include "world/world_params.h"

namespace sf {

/// The row of the algorithm called `name` (the value of swarm.algorithm); a compile error in
/// constant expressions if there is none.
consteval int algorithm_index(std::string_view name) {
  const int index = Registry::index_of(name);
  if (index < 0) throw "no such algorithm in sim/registry.h";
  return index;
}

/// "controller: cpfa, gpfa, arpc or ddsa" (the registry's names).
inline const std::string& algorithm_choice_doc() {
  static const std::string doc = [] {
    std::string text = "controller: ";
    for (std::size_t i = 0; i < Registry::size; ++i)
      text += std::string(i == 0                    ? ""
                          : i + 1 == Registry::size ? " or "
                                                    : ", ") +
              std::string(Registry::names[i]);
    return text;
  }();
  return doc;
}

struct SwarmParams {
  int algorithm = 0;  ///< row of sim/registry.h (0 = cpfa)
  std::int64_t robots = 16;
  Placement placement = Placement::kPaperGrid;
  double spacing_m = 0.2;  ///< distance between neighbouring robots at start
  /// Each grid start position moves by a uniform offset in [-jitter_m, jitter_m] along x and y
  /// (placement stream): breaks the exact symmetry of a grid, whose deterministic start is
  /// otherwise decided by floating-point ties (docs/fidelity.md, "Start-up").
  double jitter_m = 0.0;

  void visit_fields(FieldVisitor& v) {
    v.choice("algorithm", algorithm, Registry::names, algorithm_choice_doc());
    v.integer("robots", robots, {1, 100'000}, "number of robots");
    visit_enum(
        v, "placement", placement, kPlacementNames,
        "start: paper-grid (4 groups of 4 rows at (+-1,+-0.5) m), nest (grid at the origin), "
        "random (uniform, non-overlapping)");
    v.real("spacing_m", spacing_m, {0.17, 10.0}, "m", "distance between robots in the start grids");
    v.real("jitter_m", jitter_m, {0.0, 0.01}, "m",
           "uniform start offset along x and y of each grid robot (breaks the grid's symmetry)");
  }
};

enum class EndCondition { kAllDelivered, kLastPickup };
inline constexpr std::array<std::string_view, 2> kEndConditionNames = {"all-delivered",
                                                                       "last-pickup"};

struct RunParams {
  std::int64_t seed = 1;
  double max_time_s = 8000.0;
  std::int64_t ticks_per_second = 16;
  EndCondition end_condition = EndCondition::kAllDelivered;
  /// End the run once this many resources have been picked up (0: no such limit). For short
  /// comparison runs: the first k pickups of a run do not depend on what comes after.
  std::int64_t stop_after_pickups = 0;

  void visit_fields(FieldVisitor& v) {
    v.integer("seed", seed, {0, INT64_MAX}, "root seed of every random stream of the run");
    v.real("max_time_s", max_time_s, {0.0, 1.0e7, true}, "s", "simulated time limit");
    v.integer("ticks_per_second", ticks_per_second, {2, 1000},
              "control/physics rate; must be even (decisions run every tps/2 ticks)");
    visit_enum(v, "end_condition", end_condition, kEndConditionNames,
               "all-delivered (paper) or last-pickup (CPFA-ARGoS ends at the last pickup)");
    v.integer("stop_after_pickups", stop_after_pickups, {0, INT64_MAX},
              "end the run at this many pickups (0: off)");
  }
  double dt_s() const { return 1.0 / static_cast<double>(ticks_per_second); }
};

struct SimConfig {
  SwarmParams swarm;
  ArenaParams arena;
  ResourceParams resources;
  RunParams run;
  MotionParams motion;
  NoiseParams noise;            ///< sensing and motion noise, all off by default
  FailureParams failures;       ///< robot failures (world/failures.h); off by default
  Registry::Params algorithms;  ///< each algorithm's own section, in registry order

  /// The section of an algorithm's parameters, e.g. params<ArpcParams>().
  template <class P>
  P& params() {
    return std::get<P>(algorithms);
  }
  template <class P>
  const P& params() const {
    return std::get<P>(algorithms);
  }

  /// Calls fn(section_name, params) for each section in a fixed order (the key order of
  /// printed configurations and store columns).
  template <class Fn>
  void for_each_section(Fn&& fn) {
    fn("swarm", swarm);
    fn("arena", arena);
    fn("resources", resources);
    fn("run", run);
    fn("motion", motion);
    fn("noise", noise);
    fn("failures", failures);
    Registry::for_each([&](auto row) {
      using Row = typename decltype(row)::type;
      fn(Row::section, params<typename Row::Params>());
    });
  }
};

/// What the controllers and nests of a run of `config` may know of it (made once per run).
inline ControllerContext controller_context(const SimConfig& config) {
  ControllerContext c;
  c.arena_size_m = config.arena.size_m;
  c.forage_half_m = config.arena.forage_half_m();
  c.target_tolerance_m = config.motion.target_distance_tolerance_m;
  c.angle_tolerance_rad = config.motion.target_angle_tolerance_rad;
  c.forward_speed_mps = config.motion.forward_speed_mps;
  c.ticks_per_second = config.run.ticks_per_second;
  c.seed = static_cast<std::uint64_t>(config.run.seed);
  c.robots = config.swarm.robots;
  return c;
}

/// A controller built from `context` and the sections it reads (C::Params) of `config`.
template <Controller C>
C make_controller(const ControllerContext& context, const SimConfig& config) {
  return [&]<class... Ps>(std::type_identity<std::tuple<Ps...>>) {
    return C(context, config.params<Ps>()...);
  }(std::type_identity<typename C::Params>{});
}

}  // namespace sf
