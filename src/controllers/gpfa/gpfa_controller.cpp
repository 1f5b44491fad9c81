#include "controllers/gpfa/gpfa_controller.h"

#include <algorithm>

#include "controllers/gpfa/spiral_search.h"

namespace sf {

GpfaNest::GpfaNest(const SimConfig& config)
    : cpfa_(config),
      grid_(config.arena.size_m, config.gpfa.cell_size_m),
      rng_(static_cast<std::uint64_t>(config.run.seed), StreamPurpose::kNest),
      forage_half_m_(config.arena.forage_half_m()) {}

void GpfaNest::report(std::span<const Vec2> trajectory) {
  if (trajectory.empty()) return;
  ++reports_;
  grid_.add_trajectory(trajectory);
}

Vec2 GpfaNest::choose_target(Vec2 reference) {
  ++grid_trips_;
  const Vec2 c = grid_.centre_of(grid_.least_visited_around(grid_.cell_of(reference), rng_));
  return {std::clamp(c.x, -forage_half_m_, forage_half_m_),
          std::clamp(c.y, -forage_half_m_, forage_half_m_)};
}

void GpfaNest::fill_snapshot(Snapshot& snapshot) const {
  cpfa_.fill_snapshot(snapshot);
  VisitGridSnapshot& g = snapshot.visit_grid;
  g.cols = grid_.cols();
  g.rows = grid_.rows();
  g.cell_size_m = grid_.cell_size_m();
  g.origin = grid_.origin();
  g.visits = grid_.counts();
}

void GpfaNest::append_extras(std::vector<std::pair<std::string, double>>& extras) const {
  cpfa_.append_extras(extras);
  extras.emplace_back("gpfa_grid_trips", static_cast<double>(grid_trips_));
  extras.emplace_back("gpfa_reports", static_cast<double>(reports_));
  extras.emplace_back("gpfa_cells_visited", static_cast<double>(grid_.cells_visited()));
  extras.emplace_back("gpfa_cells", static_cast<double>(grid_.cell_count()));
}

GpfaController::GpfaController(const SimConfig& config, std::int64_t robots)
    : params_(&config.gpfa),
      constants_(make_cpfa_constants(config)),
      spiral_radius_m_(config.gpfa.spiral_radius_cells * config.gpfa.cell_size_m),
      robots_(static_cast<size_t>(robots)),
      points_(static_cast<size_t>(robots * config.gpfa.max_reported_points)) {
  const std::vector<CpfaRobot> cpfa = make_cpfa_robots(config, robots);
  for (size_t i = 0; i < robots_.size(); ++i) {
    robots_[i].cpfa = cpfa[i];
    // Robots first drive to the nest, where the first trip is chosen (as CPFA's first target
    // is the nest centre); the first reference is the nest's cell.
    robots_[i].cpfa.state = CpfaState::kReturning;
    robots_[i].search_start = kNestCentre;
  }
}

std::uint8_t GpfaController::state_index(std::uint32_t robot) const {
  const GpfaRobot& r = robots_[robot];
  switch (r.mode) {
    case GpfaMode::kToCell: return 4;
    case GpfaMode::kSpiral: return 5;
    case GpfaMode::kCpfa: break;
  }
  return static_cast<std::uint8_t>(r.cpfa.state);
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

bool scanning(const GpfaRobot& r, const GpfaParams& p) {
  switch (r.mode) {
    case GpfaMode::kSpiral: return true;
    case GpfaMode::kToCell: return p.scan_while_travelling;
    case GpfaMode::kCpfa: break;
  }
  return r.cpfa.state == CpfaState::kSearching;
}

}  // namespace

/// Trajectory points while scanning: where scanning starts, every report period, and where it
/// ends (recorded on the first tick after). A full buffer overwrites its last point.
void GpfaController::record(std::uint32_t robot, const Perception& in) {
  GpfaRobot& r = robots_[robot];
  const bool now = scanning(r, *params_);
  const bool started = now && !r.was_scanning;
  const bool ended = !now && r.was_scanning;
  const bool periodic = now && !started && in.clock.time_s - r.last_record_s >=
                                               params_->report_period_s - 1e-9;
  r.was_scanning = now;
  if (!(started || ended || periodic)) return;
  const std::span<Vec2> slots = buffer(robot);
  const auto slot = std::min<size_t>(static_cast<size_t>(r.points), slots.size() - 1);
  slots[slot] = in.position;
  r.points = static_cast<std::int32_t>(slot + 1);
  r.last_record_s = in.clock.time_s;
}

void GpfaController::at_nest(std::uint32_t robot, const CpfaStep& s, Nest& nest) {
  GpfaRobot& r = robots_[robot];
  const std::span<const Vec2> report = trajectory(robot);
  if (!report.empty()) r.search_start = report.front();
  nest.report(report);
  r.points = 0;
  if (r.cpfa.holding_food) cpfa_deliver(r.cpfa, s, nest.pheromones());
  if (!cpfa_informed_departure(r.cpfa, s, nest.pheromones())) {
    r.cell_target = nest.choose_target(r.search_start);
    s.out.go_to(r.cell_target, /*to_nest=*/false);
    r.cpfa.informed = false;
    r.cpfa.using_site_fidelity = false;
    r.mode = GpfaMode::kToCell;
  }
  cpfa_leave_nest(r.cpfa);
}

void GpfaController::to_cell(GpfaRobot& r, const CpfaStep& s) {
  if (params_->scan_while_travelling && s.in.clock.decision_tick() && cpfa_try_pickup(r.cpfa, s)) {
    r.mode = GpfaMode::kCpfa;
    return;
  }
  if (distance_sq(s.in.position, r.cell_target) >
      constants_.target_tolerance_m * constants_.target_tolerance_m)
    return;
  r.spiral = make_square_spiral(r.cell_target, params_->spiral_gap_m, spiral_radius_m_,
                                constants_.forage_half_m);
  r.mode = GpfaMode::kSpiral;
  spiral_search_start(r.spiral, s);
}

void GpfaController::spiral(GpfaRobot& r, const CpfaStep& s) {
  switch (spiral_search_step(r.cpfa, r.spiral, s)) {
    case SpiralSearchOutcome::kSearching: return;
    case SpiralSearchOutcome::kPickedUp: break;  // CPFA surveys, then returns home
    case SpiralSearchOutcome::kFinished:
      if (params_->random_walk_after_spiral) {
        r.cpfa.state = CpfaState::kSearching;
        r.cpfa.search_time = 0;
        cpfa_uninformed_step(r.cpfa, s);
      } else {
        cpfa_give_up(r.cpfa, s);
      }
      break;
  }
  r.mode = GpfaMode::kCpfa;
}

void GpfaController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  GpfaRobot& r = robots_[robot];
  record(robot, in);
  const CpfaStep s{constants_, in, out};
  switch (r.mode) {
    case GpfaMode::kToCell: to_cell(r, s); return;
    case GpfaMode::kSpiral: spiral(r, s); return;
    case GpfaMode::kCpfa: break;
  }
  if (r.cpfa.state == CpfaState::kReturning && nest != nullptr) {
    at_nest(robot, s, *nest);
    return;
  }
  cpfa_state_step(r.cpfa, s, nullptr);
}

}  // namespace sf
