#include "controllers/gpfa/gpfa_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/cpfa/spiral_search.h"

namespace sf {

GpfaNest::GpfaNest(const ControllerContext& context, const CpfaParams& cpfa, const GpfaParams& gpfa,
                   const GridGeometry& geometry)
    : cpfa_(cpfa),
      grid_(geometry),
      rng_(context.seed, StreamPurpose::kNest),
      forage_half_m_(context.forage_half_m),
      min_points_per_visit_(gpfa.visit_min_points),
      whole_grid_(gpfa.grid == GpfaGrid::kArena3x3) {
  const double cells = static_cast<double>(grid_.cell_count());
  milestone_cells_ = {static_cast<std::int32_t>(std::ceil(0.5 * cells - 1e-9)),
                      static_cast<std::int32_t>(std::ceil(0.9 * cells - 1e-9)), grid_.cell_count()};
  milestone_s_.fill(std::numeric_limits<double>::quiet_NaN());
}

void GpfaNest::report(std::span<const Vec2> trajectory, double time_s) {
  if (trajectory.empty()) return;
  ++reports_;
  if (min_points_per_visit_ == 0) {
    grid_.add_trajectory(trajectory);
  } else {
    grid_.add_points(trajectory, static_cast<std::int32_t>(min_points_per_visit_));
  }
  for (size_t k = 0; k < milestone_cells_.size(); ++k)
    if (std::isnan(milestone_s_[k]) && grid_.cells_visited() >= milestone_cells_[k])
      milestone_s_[k] = time_s;
}

std::int32_t GpfaNest::choose_cell(Vec2 reference) {
  ++cells_assigned_;
  return whole_grid_ ? grid_.least_visited(rng_)
                     : grid_.least_visited_around(grid_.cell_of(reference), rng_);
}

Vec2 GpfaNest::target_of(std::int32_t cell) const {
  const Vec2 c = grid_.centre_of(cell);
  return {std::clamp(c.x, -forage_half_m_, forage_half_m_),
          std::clamp(c.y, -forage_half_m_, forage_half_m_)};
}

void GpfaNest::fill_layers(Layers& layers) const {
  cpfa_.fill_pheromones(layers[kGpfaPheromones]);
  LayerGrid& g = layers[kGpfaHeatmap].grid;
  g.cols = grid_.cols();
  g.rows = grid_.rows();
  g.cell_size_m = grid_.cell_size_m();
  g.origin = grid_.origin();
  g.counts = grid_.counts();
}

void GpfaNest::append_extras(Extras& extras) const {
  cpfa_.append_extras(extras);
  extras.emplace_back("gpfa_cells_assigned", static_cast<double>(cells_assigned_));
  extras.emplace_back("gpfa_reports", static_cast<double>(reports_));
  extras.emplace_back("gpfa_cells_visited", static_cast<double>(grid_.cells_visited()));
  extras.emplace_back("gpfa_cells", static_cast<double>(grid_.cell_count()));
  extras.emplace_back("gpfa_cell_size_m", grid_.cell_size_m());
  extras.emplace_back("gpfa_cells_50pct_s", milestone_s_[0]);
  extras.emplace_back("gpfa_cells_90pct_s", milestone_s_[1]);
  extras.emplace_back("gpfa_cells_100pct_s", milestone_s_[2]);
}

GpfaController::GpfaController(const ControllerContext& context, const CpfaParams& cpfa,
                               const GpfaParams& gpfa)
    : params_(&gpfa),
      constants_(make_cpfa_constants(context, cpfa)),
      geometry_(gpfa_grid_geometry(context.arena_size_m, gpfa)),
      cell_spiral_(fit_cell_spiral(geometry_.cell_m, gpfa)),
      spiral_step_m_(gpfa.spiral_step_m > 0.0 ? gpfa.spiral_step_m : kUnboundedM),
      robots_(static_cast<size_t>(context.robots)),
      points_(static_cast<size_t>(context.robots * gpfa.max_reported_points)) {
  const std::vector<CpfaRobot> robots = make_cpfa_robots(context);
  for (size_t i = 0; i < robots_.size(); ++i) {
    robots_[i].cpfa = robots[i];
    // Robots first drive to the nest, where the first trip is chosen (as CPFA's first target
    // is the nest centre); the first reference is the nest's cell.
    robots_[i].cpfa.state = CpfaState::kReturning;
    robots_[i].reference = kNestCentre;
  }
}

void GpfaController::append_extras(Extras& extras) const {
  CpfaCounters cpfa;
  GpfaCounters gpfa;
  for (const GpfaRobot& r : robots_) {
    cpfa += r.cpfa.counters;
    gpfa.grid_trips += r.counters.grid_trips;
    gpfa.spiral_resumes += r.counters.spiral_resumes;
    gpfa.spirals_finished += r.counters.spirals_finished;
    gpfa.random_walks += r.counters.random_walks;
    gpfa.spiral_pickups += r.counters.spiral_pickups;
    gpfa.travel_pickups += r.counters.travel_pickups;
    gpfa.random_walk_pickups += r.counters.random_walk_pickups;
  }
  // Trips by kind, with CPFA's names; GPFA's uninformed trip is the grid trip (random_trips,
  // CPFA's random boundary departure, does not occur).
  extras.emplace_back("site_fidelity_trips", cpfa.site_fidelity_trips);
  extras.emplace_back("pheromone_trips", cpfa.pheromone_trips);
  extras.emplace_back("grid_trips", gpfa.grid_trips);
  extras.emplace_back("pheromones_laid", cpfa.pheromones_laid);
  extras.emplace_back("give_ups", cpfa.give_ups);
  extras.emplace_back("gpfa_spiral_resumes", gpfa.spiral_resumes);
  extras.emplace_back("gpfa_spirals_finished", gpfa.spirals_finished);
  extras.emplace_back("gpfa_random_walks", gpfa.random_walks);
  extras.emplace_back("gpfa_spiral_pickups", gpfa.spiral_pickups);
  extras.emplace_back("gpfa_travel_pickups", gpfa.travel_pickups);
  extras.emplace_back("gpfa_random_walk_pickups", gpfa.random_walk_pickups);
  extras.emplace_back("gpfa_spiral_gap_m", cell_spiral_.gap_m);
  extras.emplace_back("gpfa_spiral_rings", static_cast<double>(cell_spiral_.rings));
}

RunCost GpfaController::cost(const RunBudget& budget, const CpfaParams&, const GpfaParams& gpfa) {
  constexpr double kBytesPerCell = 8.0;  // visit count + stamp
  const double arena_m = budget.context.arena_size_m;
  const double cols = std::ceil(arena_m / gpfa_cell_size_m(arena_m, gpfa) - 1e-9);
  return {cols * cols * kBytesPerCell, "arena.size_m' / 'gpfa.cell_size_m", 0.0};
}

std::optional<std::string> GpfaController::problem(const RunBudget& budget, const CpfaParams& cpfa,
                                                   const GpfaParams& gpfa) {
  return gpfa_spiral_problem(budget.context.arena_size_m, budget.context.forward_speed_mps, cpfa,
                             gpfa);
}

std::span<Vec2> GpfaController::buffer(std::uint32_t robot) {
  const auto cap = static_cast<size_t>(params_->max_reported_points);
  return {points_.data() + robot * cap, cap};
}

std::span<const Vec2> GpfaController::trajectory(std::uint32_t robot) const {
  const auto cap = static_cast<size_t>(params_->max_reported_points);
  return {points_.data() + robot * cap, static_cast<size_t>(robots_[robot].points)};
}

namespace {

/// Whether the robot records its trajectory now: while it searches in a way that counts.
bool recording(const GpfaRobot& r, const GpfaParams& p) {
  switch (r.mode) {
    case GpfaMode::kSpiral:
      return true;
    case GpfaMode::kToCell:
      return p.report_travel;
    case GpfaMode::kCpfa:
    case GpfaMode::kRandomWalk:
      break;
  }
  return p.report_cpfa_search && r.cpfa.state == CpfaState::kSearching;
}

}  // namespace

/// Trajectory points while scanning: where scanning starts, every report period, and where it
/// ends (recorded on the first tick after). A full buffer overwrites its last point. Points of a
/// spiral are moved into the cell it searches: traffic or a ring along the cell's edge can take
/// the robot across, and the neighbour was not searched.
void GpfaController::record(std::uint32_t robot, const Perception& in) {
  GpfaRobot& r = robots_[robot];
  const bool now = recording(r, *params_);
  const bool started = now && !r.was_scanning;
  const bool ended = !now && r.was_scanning;
  const bool periodic =
      now && !started && in.clock.time_s - r.last_record_s >= params_->report_period_s - 1e-9;
  r.was_scanning = now;
  if (now) r.record_cell = r.mode == GpfaMode::kSpiral ? r.spiral_cell : -1;
  if (!(started || ended || periodic)) return;
  const std::span<Vec2> slots = buffer(robot);
  const auto slot = std::min<size_t>(static_cast<size_t>(r.points), slots.size() - 1);
  slots[slot] = r.record_cell >= 0 ? geometry_.clamp_into(r.record_cell, in.position) : in.position;
  r.points = static_cast<std::int32_t>(slot + 1);
  r.last_record_s = in.clock.time_s;
}

/// In place of CPFA's random departure: resume the spiral a pickup interrupted, or drive to the
/// cell the nest chooses.
void GpfaController::grid_departure(GpfaRobot& r, const CpfaStep& s, Nest& nest) {
  ++r.counters.grid_trips;
  if (r.spiral_pending) {
    ++r.counters.spiral_resumes;
  } else {
    r.target_cell = nest.choose_cell(r.reference);
    r.cell_target = nest.target_of(r.target_cell);
  }
  s.out.go_to(r.cell_target, /*to_nest=*/false);
  r.cpfa.informed = false;
  r.cpfa.using_site_fidelity = false;
  r.mode = GpfaMode::kToCell;
}

void GpfaController::at_nest(std::uint32_t robot, const CpfaStep& s, Nest& nest) {
  GpfaRobot& r = robots_[robot];
  nest.report(trajectory(robot), s.in.clock.time_s);
  r.points = 0;
  if (r.cpfa.holding_food) cpfa_deliver(r.cpfa, s, nest.pheromones());
  if (!cpfa_informed_departure(r.cpfa, s, nest.pheromones())) grid_departure(r, s, nest);
  cpfa_leave_nest(r.cpfa);
}

void GpfaController::to_cell(GpfaRobot& r, const CpfaStep& s) {
  if (params_->scan_while_travelling && s.in.clock.decision_tick() && cpfa_try_pickup(r.cpfa, s)) {
    ++r.counters.travel_pickups;
    r.mode = GpfaMode::kCpfa;
    return;
  }
  if (distance_sq(s.in.position, r.cell_target) >
      constants_.target_tolerance_m * constants_.target_tolerance_m)
    return;
  if (r.spiral_pending) {
    r.spiral_pending = false;
    r.mode = GpfaMode::kSpiral;
    r.reference = geometry_.centre_of(r.spiral_cell);
    spiral_search_start(r.spiral, s);
  } else {
    start_spiral(r, s);
  }
}

void GpfaController::start_spiral(GpfaRobot& r, const CpfaStep& s) {
  // Centred on the target: the cell centre, or for a cell past the arena edge the nearest point
  // of the forage square, from which the spiral still reaches the part of the cell inside it.
  r.spiral_cell = r.target_cell;
  r.spiral = make_square_spiral(r.cell_target, cell_spiral_.gap_m, cell_spiral_.radius_m,
                                constants_.forage_half_m);
  r.spiral.max_step_m = spiral_step_m_;
  r.spiral_pending = false;
  r.mode = GpfaMode::kSpiral;
  r.reference = geometry_.centre_of(r.spiral_cell);
  spiral_search_start(r.spiral, s);
}

void GpfaController::spiral(GpfaRobot& r, const CpfaStep& s) {
  switch (spiral_search_step(r.cpfa, r.spiral, s)) {
    case SpiralSearchOutcome::kSearching:
      return;
    case SpiralSearchOutcome::kPickedUp:  // CPFA surveys, then returns home
      ++r.counters.spiral_pickups;
      r.spiral_pending = params_->resume_interrupted_spiral;
      r.cell_target = s.in.position;
      break;
    case SpiralSearchOutcome::kFinished:
      ++r.counters.spirals_finished;
      if (params_->random_walk_after_spiral) {
        ++r.counters.random_walks;
        r.cpfa.state = CpfaState::kSearching;
        r.cpfa.search_time = 0;
        cpfa_uninformed_step(r.cpfa, s);
        r.mode = GpfaMode::kRandomWalk;
        return;
      }
      cpfa_give_up(r.cpfa, s);
      break;
  }
  r.mode = GpfaMode::kCpfa;
}

void GpfaController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  GpfaRobot& r = robots_[robot];
  record(robot, in);
  const CpfaStep s{constants_, in, out};
  switch (r.mode) {
    case GpfaMode::kToCell:
      to_cell(r, s);
      return;
    case GpfaMode::kSpiral:
      spiral(r, s);
      return;
    case GpfaMode::kRandomWalk:  // CPFA's SEARCHING, until a pickup or a give-up ends it
      cpfa_state_step(r.cpfa, s, nullptr);
      r.counters.random_walk_pickups += r.cpfa.holding_food;
      if (r.cpfa.state != CpfaState::kSearching) r.mode = GpfaMode::kCpfa;
      return;
    case GpfaMode::kCpfa:
      break;
  }
  if (r.cpfa.state == CpfaState::kReturning && nest != nullptr) {
    at_nest(robot, s, *nest);
    return;
  }
  cpfa_state_step(r.cpfa, s, nullptr);
}

}  // namespace sf
