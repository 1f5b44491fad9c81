#pragma once
// GPFA, the grid-based CPFA (ARPC paper §2; arXiv 2605.21947): CPFA with site fidelity and
// pheromones, but in place of the uninformed random departure the nest sends the robot to the
// least-visited cell of the 3x3 block around the cell of its last spiral search; the robot
// drives to the cell centre and searches the cell along a square spiral. Robots record their
// search trajectory and report it at the nest, which counts the cells it crossed.
// Choices and reasons: docs/fidelity.md "GPFA".
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/gpfa/visit_grid.h"
#include "motion/spiral.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"

namespace sf {

/// The nest: CPFA's pheromone list plus the visit grid, and the stream for tie-breaking.
class GpfaNest {
 public:
  explicit GpfaNest(const SimConfig& config);
  void pre_step(const TickClock& clock) { cpfa_.pre_step(clock); }
  void post_step(const TickClock&) {}
  PheromoneList& pheromones() { return cpfa_.pheromones(); }

  /// A returning robot's trajectory: each cell holding at least gpfa.visit_min_points of its
  /// points gains a visit (with 0: every cell the polyline through them crosses).
  void report(std::span<const Vec2> trajectory);
  /// Target of a grid trip: the centre (kept inside the forage square) of the least-visited
  /// cell of the 3x3 block around the cell containing `reference`.
  Vec2 choose_target(Vec2 reference);
  /// A robot reports that it resumes an interrupted spiral instead of asking for a cell.
  void note_resume() { ++spiral_resumes_; }
  const VisitGrid& grid() const { return grid_; }

  void fill_snapshot(Snapshot& snapshot) const;
  void append_extras(std::vector<std::pair<std::string, double>>& extras) const;

 private:
  CpfaNest cpfa_;
  VisitGrid grid_;
  Rng rng_;
  double forage_half_m_;
  std::int64_t min_points_per_visit_;
  std::int64_t reports_ = 0;
  std::int64_t grid_trips_ = 0;
  std::int64_t spiral_resumes_ = 0;
};

/// What a GPFA robot does beyond CPFA's states.
enum class GpfaMode : std::uint8_t { kCpfa, kToCell, kSpiral };
inline constexpr std::array<std::string_view, 6> kGpfaStateNames = {
    "departing", "searching", "returning", "surveying", "to_cell", "spiralling"};

struct GpfaRobot {
  CpfaRobot cpfa;
  GpfaMode mode = GpfaMode::kCpfa;
  SquareSpiral spiral;
  Vec2 cell_target;             ///< where the spiral starts (cell centre) or resumes (pickup point)
  bool spiral_pending = false;  ///< `spiral` was cut short by a pickup and will be resumed
  Vec2 reference;               ///< centre of the robot's last spiral: its 3x3 block is around it
  std::int32_t points = 0;      ///< trajectory points recorded this trip
  double last_record_s = 0.0;
  bool was_scanning = false;
};

class GpfaController {
 public:
  using Nest = GpfaNest;
  GpfaController(const SimConfig& config, std::int64_t robots);

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  std::uint8_t state_index(std::uint32_t robot) const;
  static std::span<const std::string_view> state_names() { return kGpfaStateNames; }
  void fill_snapshot(Snapshot&) const {}
  const GpfaRobot& robot(std::uint32_t i) const { return robots_[i]; }
  std::span<const Vec2> trajectory(std::uint32_t robot) const;

 private:
  std::span<Vec2> buffer(std::uint32_t robot);
  void record(std::uint32_t robot, const Perception& in);
  void at_nest(std::uint32_t robot, const CpfaStep& s, Nest& nest);
  void grid_departure(GpfaRobot& r, const CpfaStep& s, Nest& nest);
  void to_cell(GpfaRobot& r, const CpfaStep& s);
  void start_spiral(GpfaRobot& r, const CpfaStep& s, Vec2 centre);
  void spiral(GpfaRobot& r, const CpfaStep& s);

  const GpfaParams* params_;
  CpfaConstants constants_;
  double spiral_radius_m_;
  std::vector<GpfaRobot> robots_;
  std::vector<Vec2> points_;  ///< robots x max_reported_points, allocated once
};

}  // namespace sf
