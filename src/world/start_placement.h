#pragma once
// Robot start poses: the ARPC experiments' four grid groups ("paper-grid"), CPFA-ARGoS's grid
// at the nest ("nest"), or uniform non-overlapping positions ("random"). Grid coordinates
// follow ARGoS's <distribute><position method="grid"> (space.cpp GridGenerator): slot i of a
// layout (cols, rows) sits at centre + ((cols-1)/2 - i % cols, (rows-1)/2 - i / cols) * d.
// How other robot counts extend the paper grid is in docs/fidelity.md, "Resource layouts".
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "core/vec2.h"
#include "world/world_params.h"

namespace sf {

/// Where the robots start (swarm.placement).
enum class Placement { kPaperGrid, kNest, kRandom };
inline constexpr std::array<std::string_view, 3> kPlacementNames = {"paper-grid", "nest", "random"};

/// Paper grid: group centres in robot-id order (ARPC XML: NW, NE, SW, SE groups), m.
inline constexpr std::array<Vec2, 4> kPaperGridCentres = {Vec2{-1.0, 0.5}, Vec2{1.0, 0.5},
                                                          Vec2{-1.0, -0.5}, Vec2{1.0, -0.5}};
/// Paper grid: robots per row (ARGoS layout "4, 1, 1").
inline constexpr std::int64_t kPaperGridRowLength = 4;
/// Draws one random start position may take before placement is declared impossible.
inline constexpr std::int64_t kMaxStartDraws = 1'000'000;

struct StartPose {
  Vec2 position;             ///< robot centre, m
  double heading_rad = 0.0;  ///< world-frame heading, rad (0 = +x)
};

/// Start positions and headings of `robots` robots (index = robot id). paper-grid: robots
/// split round-robin over the four groups (group g gets robots/4, +1 if g < robots % 4),
/// ids group by group; slot j of a group is column j % 4 of row j / 4, columns spacing_m
/// apart along x as ARGoS places them (first slot at centre + 1.5 spacing), rows spacing_m
/// apart growing away from the x axis (row 0 at the paper's y = +-0.5). nest: ARGoS grid of
/// ceil(sqrt(n)) rows x ceil(n / rows) columns centred at the origin (6 robots: 2 x 3 at 0.2
/// m, the CPFA-ARGoS default). random: uniform inside the arena, at least 2 kRobotRadius_m
/// apart, drawn from rng (the grids draw nothing). Heading 0 for all.
/// Throws std::invalid_argument when start_placement_problem reports a problem or random
/// placement fails after kMaxStartDraws draws for one robot.
std::vector<StartPose> start_poses(std::int64_t robots, Placement placement, double spacing_m,
                                   const ArenaParams& arena, Rng& rng);

/// std::nullopt if the robots can be placed; otherwise a one-line reason (a grid robot
/// outside the arena or overlapping another; random robots that cannot fit by area).
std::optional<std::string> start_placement_problem(std::int64_t robots, Placement placement,
                                                   double spacing_m, const ArenaParams& arena);

}  // namespace sf
