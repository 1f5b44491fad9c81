#include "controllers/gpfa/gpfa_controller.h"

#include <algorithm>

#include "controllers/gpfa/spiral_search.h"

namespace sf {

GpfaNest::GpfaNest(const SimConfig& config)
    : cpfa_(config),
      grid_(config.arena.size_m, config.gpfa.cell_size_m),
      rng_(static_cast<std::uint64_t>(config.run.seed), StreamPurpose::kNest),
      forage_half_m_(config.arena.forage_half_m()),
      min_points_per_visit_(config.gpfa.visit_min_points) {}

void GpfaNest::report(std::span<const Vec2> trajectory) {
  if (trajectory.empty()) return;
  ++reports_;
  if (min_points_per_visit_ == 0) {
    grid_.add_trajectory(trajectory);
  } else {
    grid_.add_points(trajectory, static_cast<std::int32_t>(min_points_per_visit_));
  }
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
  extras.emplace_back("gpfa_spiral_resumes", static_cast<double>(spiral_resumes_));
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
    robots_[i].reference = kNestCentre;
  }
}

std::uint8_t GpfaController::state_index(std::uint32_t robot) const {
  const GpfaRobot& r = robots_[robot];
  switch (r.mode) {
    case GpfaMode::kToCell:
      return 4;
    case GpfaMode::kSpiral:
      return 5;
    case GpfaMode::kCpfa:
      break;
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

/// Whether the robot records its trajectory now: while it searches in a way that counts.
bool recording(const GpfaRobot& r, const GpfaParams& p) {
  switch (r.mode) {
    case GpfaMode::kSpiral:
      return true;
    case GpfaMode::kToCell:
      return p.scan_while_travelling;
    case GpfaMode::kCpfa:
      break;
  }
  return p.report_cpfa_search && r.cpfa.state == CpfaState::kSearching;
}

}  // namespace

/// Trajectory points while scanning: where scanning starts, every report period, and where it
/// ends (recorded on the first tick after). A full buffer overwrites its last point.
void GpfaController::record(std::uint32_t robot, const Perception& in) {
  GpfaRobot& r = robots_[robot];
  const bool now = recording(r, *params_);
  const bool started = now && !r.was_scanning;
  const bool ended = !now && r.was_scanning;
  const bool periodic =
      now && !started && in.clock.time_s - r.last_record_s >= params_->report_period_s - 1e-9;
  r.was_scanning = now;
  if (!(started || ended || periodic)) return;
  const std::span<Vec2> slots = buffer(robot);
  const auto slot = std::min<size_t>(static_cast<size_t>(r.points), slots.size() - 1);
  slots[slot] = in.position;
  r.points = static_cast<std::int32_t>(slot + 1);
  r.last_record_s = in.clock.time_s;
}

/// In place of CPFA's random departure: resume the spiral a pickup interrupted, or drive to the
/// cell the nest chooses.
void GpfaController::grid_departure(GpfaRobot& r, const CpfaStep& s, Nest& nest) {
  if (r.spiral_pending) {
    nest.note_resume();
  } else {
    r.cell_target = nest.choose_target(r.reference);
  }
  s.out.go_to(r.cell_target, /*to_nest=*/false);
  r.cpfa.informed = false;
  r.cpfa.using_site_fidelity = false;
  r.mode = GpfaMode::kToCell;
}

void GpfaController::at_nest(std::uint32_t robot, const CpfaStep& s, Nest& nest) {
  GpfaRobot& r = robots_[robot];
  nest.report(trajectory(robot));
  r.points = 0;
  if (r.cpfa.holding_food) cpfa_deliver(r.cpfa, s, nest.pheromones());
  if (!cpfa_informed_departure(r.cpfa, s, nest.pheromones())) grid_departure(r, s, nest);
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
  if (r.spiral_pending) {
    r.spiral_pending = false;
    r.mode = GpfaMode::kSpiral;
    r.reference = r.spiral.centre;
    spiral_search_start(r.spiral, s);
  } else {
    start_spiral(r, s, r.cell_target);
  }
}

void GpfaController::start_spiral(GpfaRobot& r, const CpfaStep& s, Vec2 centre) {
  r.spiral =
      make_square_spiral(centre, params_->spiral_gap_m, spiral_radius_m_, constants_.forage_half_m);
  r.spiral_pending = false;
  r.mode = GpfaMode::kSpiral;
  r.reference = centre;
  spiral_search_start(r.spiral, s);
}

void GpfaController::spiral(GpfaRobot& r, const CpfaStep& s) {
  switch (spiral_search_step(r.cpfa, r.spiral, s)) {
    case SpiralSearchOutcome::kSearching:
      return;
    case SpiralSearchOutcome::kPickedUp:  // CPFA surveys, then returns home
      r.spiral_pending = params_->resume_interrupted_spiral;
      r.cell_target = s.in.position;
      break;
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
    case GpfaMode::kToCell:
      to_cell(r, s);
      return;
    case GpfaMode::kSpiral:
      spiral(r, s);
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
