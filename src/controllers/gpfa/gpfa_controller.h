#pragma once
// GPFA, the grid-based CPFA (ARPC paper §2, §4; arXiv 2605.21947): CPFA with site fidelity and
// pheromones, but in place of the uninformed random departure the nest sends the robot to the
// least-visited cell of a coarse grid (by default 3 x 3 cells over the arena; gpfa.grid); the
// robot drives to the cell centre and searches the whole cell along a square spiral fitted to it
// (gpfa_geometry.h), then, if it found nothing, goes on with CPFA's random walk. Robots record
// their spiral and report it at the nest, which credits the cell spiralled.
// Choices and reasons: docs/fidelity.md "GPFA".
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/cpfa/layered_states.h"
#include "controllers/gpfa/gpfa_geometry.h"
#include "controllers/gpfa/gpfa_params.h"
#include "controllers/gpfa/visit_grid.h"
#include "core/layers.h"
#include "motion/spiral.h"

namespace sf {

/// What GPFA shows the viewer: the nest's visit grid and CPFA's pheromones.
enum GpfaLayer { kGpfaHeatmap, kGpfaPheromones };
inline constexpr std::array<LayerSpec, 2> kGpfaLayers = {
    LayerSpec{"heatmap", "GPFA visit heat map", LayerKind::kHeatmap, "#ff7f0e", ""},
    kPheromoneLayer};

/// The nest: CPFA's pheromone list plus the visit grid, and the stream for tie-breaking.
class GpfaNest {
 public:
  GpfaNest(const ControllerContext& context, const CpfaParams& cpfa, const GpfaParams& gpfa,
           const GridGeometry& geometry);
  void pre_step(const TickClock& clock) { cpfa_.pre_step(clock); }
  void post_step(const TickClock&) {}
  PheromoneList& pheromones() { return cpfa_.pheromones(); }

  /// A returning robot's trajectory: each cell holding at least gpfa.visit_min_points of its
  /// points gains a visit (with 0: every cell the polyline through them crosses).
  /// `time_s` is the time of the report (for the cells-visited milestones).
  void report(std::span<const Vec2> trajectory, double time_s);
  /// The cell of a grid trip: the least-visited cell of the grid (arena-3x3) or of the 3x3
  /// block around the cell containing `reference` (fixed-size).
  std::int32_t choose_cell(Vec2 reference);
  /// Where a robot drives to search `cell`: its centre, kept inside the forage square.
  Vec2 target_of(std::int32_t cell) const;

  const VisitGrid& grid() const { return grid_; }
  void fill_layers(Layers& layers) const;
  void append_extras(Extras& extras) const;

 private:
  CpfaNest cpfa_;
  VisitGrid grid_;
  Rng rng_;
  double forage_half_m_;
  std::int64_t min_points_per_visit_;
  bool whole_grid_;  ///< choose among all cells (arena-3x3), else the block around the reference
  std::int64_t reports_ = 0;
  std::int64_t cells_assigned_ = 0;
  /// Cells-visited milestones: the counts 50 %, 90 %, 100 % of the cells, and when reached.
  std::array<std::int32_t, 3> milestone_cells_{};
  std::array<double, 3> milestone_s_{};
};

/// What a GPFA robot does: CPFA's state machine, the drive to a cell, its spiral, or CPFA's
/// random walk after an empty spiral (CPFA's SEARCHING; any other CPFA state ends it).
enum class GpfaMode : std::uint8_t { kCpfa, kToCell, kSpiral, kRandomWalk };
inline constexpr LayeredStates<GpfaMode, GpfaMode::kCpfa, 4> kGpfaStates{
    {"departing", "searching", "returning", "surveying", "to_cell", "spiralling", "random_walk"}};

/// GPFA's per-robot telemetry (CPFA's trip counters live in CpfaRobot::counters).
struct GpfaCounters {
  std::int32_t grid_trips = 0;        ///< uninformed departures: to a new cell or to resume one
  std::int32_t spiral_resumes = 0;    ///< grid trips that resume an interrupted spiral
  std::int32_t spirals_finished = 0;  ///< spirals followed to their end without a find
  std::int32_t random_walks = 0;      ///< random walks started after an empty spiral
  std::int32_t spiral_pickups = 0;
  std::int32_t travel_pickups = 0;  ///< on the way to a cell
  std::int32_t random_walk_pickups = 0;
};

struct GpfaRobot {
  CpfaRobot cpfa;
  GpfaMode mode = GpfaMode::kCpfa;
  SquareSpiral spiral;
  std::int32_t spiral_cell = 0;  ///< the cell `spiral` searches; its points are credited to it
  std::int32_t target_cell = 0;  ///< the cell of the grid trip under way
  Vec2 cell_target;             ///< where the spiral starts (cell centre) or resumes (pickup point)
  bool spiral_pending = false;  ///< `spiral` was cut short by a pickup and will be resumed
  Vec2 reference;               ///< centre of the robot's last spiral: its 3x3 block is around it
  std::int32_t points = 0;      ///< trajectory points recorded this trip
  std::int32_t record_cell = -1;  ///< cell the points being recorded are credited to (-1: none)
  double last_record_s = 0.0;
  bool was_scanning = false;
  GpfaCounters counters;
};

class GpfaController {
 public:
  using Params = std::tuple<CpfaParams, GpfaParams>;
  using Nest = GpfaNest;
  GpfaController(const ControllerContext& context, const CpfaParams& cpfa, const GpfaParams& gpfa);
  Nest make_nest(const ControllerContext& context) const {
    return Nest(context, *constants_.params, *params_, geometry_);
  }

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  std::uint8_t state_index(std::uint32_t robot) const {
    return kGpfaStates.index(robots_[robot].mode, robots_[robot].cpfa.state);
  }
  static std::span<const std::string_view> state_names() { return kGpfaStates.names(); }
  static std::span<const LayerSpec> layers() { return kGpfaLayers; }
  void append_extras(Extras& extras) const;
  const GpfaRobot& robot(std::uint32_t i) const { return robots_[i]; }
  std::span<const Vec2> trajectory(std::uint32_t robot) const;
  const CellSpiral& cell_spiral() const { return cell_spiral_; }

  /// The visit grid's memory.
  static RunCost cost(const RunBudget& budget, const CpfaParams& cpfa, const GpfaParams& gpfa);
  /// A spiral that leaves part of its cell unscanned (gpfa_spiral_problem).
  static std::optional<std::string> problem(const RunBudget& budget, const CpfaParams& cpfa,
                                            const GpfaParams& gpfa);

 private:
  std::span<Vec2> buffer(std::uint32_t robot);
  void record(std::uint32_t robot, const Perception& in);
  void at_nest(std::uint32_t robot, const CpfaStep& s, Nest& nest);
  void grid_departure(GpfaRobot& r, const CpfaStep& s, Nest& nest);
  void to_cell(GpfaRobot& r, const CpfaStep& s);
  void start_spiral(GpfaRobot& r, const CpfaStep& s);
  void spiral(GpfaRobot& r, const CpfaStep& s);

  const GpfaParams* params_;
  CpfaConstants constants_;
  GridGeometry geometry_;
  CellSpiral cell_spiral_;
  double spiral_step_m_;
  std::vector<GpfaRobot> robots_;
  std::vector<Vec2> points_;  ///< robots x max_reported_points, allocated once
};
static_assert(Controller<GpfaController>);

}  // namespace sf
