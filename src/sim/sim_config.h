#pragma once
// The fully resolved configuration of one run: every section's params struct with
// in-class defaults (= the paper's Experiment II setup with CPFA). A run is a pure
// function of this and its seed (run.seed). Parsing lives in experiment/config.
#include <array>
#include <cstdint>
#include <string_view>

#include "controllers/arpc/arpc_params.h"
#include "controllers/cpfa/cpfa_params.h"
#include "controllers/ddsa/ddsa_params.h"
#include "controllers/gpfa/gpfa_params.h"
#include "core/fields.h"
#include "motion/motion_params.h"
#include "world/world_params.h"

namespace sf {

enum class Algorithm { kCpfa, kGpfa, kArpc, kDdsa };
inline constexpr std::array<std::string_view, 4> kAlgorithmNames = {"cpfa", "gpfa", "arpc", "ddsa"};

enum class Placement { kPaperGrid, kNest, kRandom };
inline constexpr std::array<std::string_view, 3> kPlacementNames = {"paper-grid", "nest", "random"};

struct SwarmParams {
  Algorithm algorithm = Algorithm::kCpfa;
  std::int64_t robots = 16;
  Placement placement = Placement::kPaperGrid;
  double spacing_m = 0.2;  ///< distance between neighbouring robots at start
  /// Each grid start position moves by a uniform offset in [-jitter_m, jitter_m] along x and y
  /// (placement stream): breaks the exact symmetry of a grid, whose deterministic start is
  /// otherwise decided by floating-point ties (docs/fidelity.md, "Start-up").
  double jitter_m = 0.0;

  void visit_fields(FieldVisitor& v) {
    visit_enum(v, "algorithm", algorithm, kAlgorithmNames, "controller: cpfa, gpfa, arpc or ddsa");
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
  CpfaParams cpfa;
  GpfaParams gpfa;
  ArpcParams arpc;
  DdsaParams ddsa;

  /// Calls fn(section_name, params) for each section in a fixed order (the key order of
  /// printed configurations and store columns).
  template <class Fn>
  void for_each_section(Fn&& fn) {
    fn("swarm", swarm);
    fn("arena", arena);
    fn("resources", resources);
    fn("run", run);
    fn("motion", motion);
    fn("cpfa", cpfa);
    fn("gpfa", gpfa);
    fn("arpc", arpc);
    fn("ddsa", ddsa);
  }
};

}  // namespace sf
