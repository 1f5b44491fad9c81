#include "world/start_placement.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "world/resource_layout.h"  // SeparationGrid

namespace sf {
namespace {

/// Robots may not start closer than two body radii (centre to centre).
constexpr double kMinRobotGap_m = 2.0 * kRobotRadius_m;
/// Grid coordinates are sums of products; allow this much rounding in the checks.
constexpr double kGeometryTolerance_m = 1e-9;

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

std::int64_t ceil_sqrt(std::int64_t n) {
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(n)));
  while (r * r < n) ++r;
  while (r > 1 && (r - 1) * (r - 1) >= n) --r;
  return r;
}

/// ARGoS grid slot: layout (cols, rows) centred at `centre`, slot i = column i % cols, row
/// i / cols, the first slot at the +x/+y corner.
Vec2 argos_grid_slot(Vec2 centre, std::int64_t cols, std::int64_t rows, std::int64_t i,
                     double spacing_m) {
  const double col = static_cast<double>(i % cols);
  const double row = static_cast<double>(i / cols);
  return {centre.x + (0.5 * static_cast<double>(cols - 1) - col) * spacing_m,
          centre.y + (0.5 * static_cast<double>(rows - 1) - row) * spacing_m};
}

std::vector<StartPose> paper_grid(std::int64_t robots, double spacing_m) {
  std::vector<StartPose> poses;
  poses.reserve(static_cast<std::size_t>(robots));
  const auto groups = static_cast<std::int64_t>(kPaperGridCentres.size());
  for (std::int64_t g = 0; g < groups; ++g) {
    const Vec2 centre = kPaperGridCentres[static_cast<std::size_t>(g)];
    const std::int64_t in_group = robots / groups + (g < robots % groups ? 1 : 0);
    const double away_from_axis = centre.y >= 0.0 ? 1.0 : -1.0;
    for (std::int64_t j = 0; j < in_group; ++j) {
      // One ARGoS row of 4 per row index; later rows are shifted away from the x axis.
      Vec2 p = argos_grid_slot(centre, kPaperGridRowLength, 1, j % kPaperGridRowLength, spacing_m);
      p.y += away_from_axis * static_cast<double>(j / kPaperGridRowLength) * spacing_m;
      poses.push_back({p, 0.0});
    }
  }
  return poses;
}

std::vector<StartPose> nest_grid(std::int64_t robots, double spacing_m) {
  const std::int64_t rows = ceil_sqrt(robots);
  const std::int64_t cols = (robots + rows - 1) / rows;
  std::vector<StartPose> poses;
  poses.reserve(static_cast<std::size_t>(robots));
  for (std::int64_t i = 0; i < robots; ++i)
    poses.push_back({argos_grid_slot(Vec2{0.0, 0.0}, cols, rows, i, spacing_m), 0.0});
  return poses;
}

/// Half side of the square robot centres must stay in (body fully inside the arena).
double centre_half_m(const ArenaParams& arena) { return arena.half_m() - kRobotRadius_m; }

std::optional<std::string> grid_problem(const std::vector<StartPose>& poses, const char* name,
                                        double spacing_m, const ArenaParams& arena) {
  const double limit = centre_half_m(arena) + kGeometryTolerance_m;
  const double gap = kMinRobotGap_m - kGeometryTolerance_m;
  SeparationGrid placed(arena.half_m(), kMinRobotGap_m);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Vec2 p = poses[i].position;
    if (std::abs(p.x) > limit || std::abs(p.y) > limit)
      return std::string(name) + " start of " + std::to_string(poses.size()) + " robots at " +
             num(spacing_m) + " m spacing puts robot " + std::to_string(i) + " at (" + num(p.x) +
             ", " + num(p.y) + ") m, outside a " + num(arena.size_m) +
             " m arena (centres must stay within " + num(centre_half_m(arena)) + " m)";
    if (placed.any_closer(p, gap * gap)) {
      std::size_t j = 0;
      while (j < i && distance_sq(poses[j].position, p) >= gap * gap) ++j;
      return std::string(name) + " start of " + std::to_string(poses.size()) + " robots at " +
             num(spacing_m) + " m spacing puts robots " + std::to_string(j) + " and " +
             std::to_string(i) + " " + num(distance(poses[j].position, p)) +
             " m apart; robots need " + num(kMinRobotGap_m) + " m";
    }
    placed.insert(p);
  }
  return std::nullopt;
}

std::optional<std::string> random_problem(std::int64_t robots, const ArenaParams& arena) {
  if (centre_half_m(arena) <= 0.0)
    return "a " + num(arena.size_m) + " m arena is smaller than one robot";
  const double need_m2 =
      static_cast<double>(robots) * std::numbers::pi * kRobotRadius_m * kRobotRadius_m;
  const double have_m2 = arena.size_m * arena.size_m;
  if (need_m2 > have_m2)
    return std::to_string(robots) + " random robots need at least " + num(need_m2) +
           " m^2 (a disk of radius " + num(kRobotRadius_m) + " m each) but a " + num(arena.size_m) +
           " m arena has " + num(have_m2) + " m^2";
  return std::nullopt;
}

std::vector<StartPose> random_poses(std::int64_t robots, const ArenaParams& arena, Rng& rng) {
  const double half = centre_half_m(arena);
  SeparationGrid placed(arena.half_m(), kMinRobotGap_m);
  std::vector<StartPose> poses;
  poses.reserve(static_cast<std::size_t>(robots));
  for (std::int64_t i = 0; i < robots; ++i) {
    std::int64_t draws = 0;
    Vec2 p;
    do {
      if (draws++ == kMaxStartDraws)
        throw std::invalid_argument(
            "cannot place " + std::to_string(robots) + " random robots in a " + num(arena.size_m) +
            " m arena: no free position for robot " + std::to_string(i) + " after " +
            std::to_string(kMaxStartDraws) + " draws; use fewer robots");
      const double x = rng.uniform(-half, half);
      const double y = rng.uniform(-half, half);
      p = {x, y};
    } while (placed.any_closer(p, kMinRobotGap_m * kMinRobotGap_m));
    placed.insert(p);
    poses.push_back({p, 0.0});
  }
  return poses;
}

}  // namespace

std::vector<StartPose> start_poses(std::int64_t robots, Placement placement, double spacing_m,
                                   const ArenaParams& arena, Rng& rng) {
  if (auto problem = start_placement_problem(robots, placement, spacing_m, arena))
    throw std::invalid_argument(*problem);
  switch (placement) {
    case Placement::kPaperGrid:
      return paper_grid(robots, spacing_m);
    case Placement::kNest:
      return nest_grid(robots, spacing_m);
    case Placement::kRandom:
      break;
  }
  return random_poses(robots, arena, rng);
}

std::optional<std::string> start_placement_problem(std::int64_t robots, Placement placement,
                                                   double spacing_m, const ArenaParams& arena) {
  if (robots < 1) return "need at least one robot, got " + std::to_string(robots);
  switch (placement) {
    case Placement::kPaperGrid:
      return grid_problem(paper_grid(robots, spacing_m), "paper-grid", spacing_m, arena);
    case Placement::kNest:
      return grid_problem(nest_grid(robots, spacing_m), "nest", spacing_m, arena);
    case Placement::kRandom:
      break;
  }
  return random_problem(robots, arena);
}

}  // namespace sf
