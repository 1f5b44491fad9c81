#include "world/start_placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sf {
namespace {

constexpr double kEps = 1e-9;

ArenaParams arena_of(double size_m) {
  ArenaParams a;
  a.size_m = size_m;
  return a;
}

std::vector<StartPose> poses_of(std::int64_t robots, Placement placement, double spacing_m = 0.2,
                                double arena_m = 14.0, std::uint64_t seed = 1) {
  Rng rng(seed, StreamPurpose::kPlacement);
  return start_poses(robots, placement, spacing_m, arena_of(arena_m), rng);
}

void expect_poses_near(const std::vector<StartPose>& got, const std::vector<Vec2>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].position.x, expected[i].x, kEps) << "robot " << i;
    EXPECT_NEAR(got[i].position.y, expected[i].y, kEps) << "robot " << i;
    EXPECT_EQ(got[i].heading_rad, 0.0) << "robot " << i;
  }
}

void expect_no_overlap_inside(const std::vector<StartPose>& poses, double arena_m) {
  const double limit = 0.5 * arena_m - kRobotRadius_m + kEps;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Vec2 p = poses[i].position;
    EXPECT_LE(std::max(std::abs(p.x), std::abs(p.y)), limit) << "robot " << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(distance(p, poses[j].position), 2.0 * kRobotRadius_m - kEps)
          << "robots " << j << " and " << i << " of " << poses.size();
    }
  }
}

TEST(StartPlacement, PaperGridMatchesTheArpcXmlFor16Robots) {
  // ARGoS grid, layout 4x1x1, distances 0.2: x = centre + 0.3 - 0.2 i, groups NW, NE, SW, SE.
  const std::vector<Vec2> expected = {
      {-0.7, 0.5},  {-0.9, 0.5},  {-1.1, 0.5},  {-1.3, 0.5},   // Cluster_0..3
      {1.3, 0.5},   {1.1, 0.5},   {0.9, 0.5},   {0.7, 0.5},    // Cluster_NE_0..3
      {-0.7, -0.5}, {-0.9, -0.5}, {-1.1, -0.5}, {-1.3, -0.5},  // Cluster_SW_0..3
      {1.3, -0.5},  {1.1, -0.5},  {0.9, -0.5},  {0.7, -0.5}};  // Cluster_SE_0..3
  expect_poses_near(poses_of(16, Placement::kPaperGrid), expected);
}

TEST(StartPlacement, PaperGridSplitsOtherCountsRoundRobinAndGrowsRowsOutward) {
  // 6 robots: groups of 2, 2, 1, 1.
  expect_poses_near(poses_of(6, Placement::kPaperGrid),
                    {{-0.7, 0.5}, {-0.9, 0.5}, {1.3, 0.5}, {1.1, 0.5}, {-0.7, -0.5}, {1.3, -0.5}});
  // 20 robots: five per group, the fifth starts a second row 0.2 m further from the x axis.
  const auto poses = poses_of(20, Placement::kPaperGrid);
  ASSERT_EQ(poses.size(), 20u);
  EXPECT_NEAR(poses[4].position.x, -0.7, kEps);
  EXPECT_NEAR(poses[4].position.y, 0.7, kEps);
  EXPECT_NEAR(poses[19].position.x, 1.3, kEps);
  EXPECT_NEAR(poses[19].position.y, -0.7, kEps);
}

TEST(StartPlacement, NestGridIsTheCpfaArgosDefaultFor6Robots) {
  // CPFA-ARGoS: grid at the origin, layout 2x3, distances 0.2 (x = +-0.1, y = 0.2, 0, -0.2).
  expect_poses_near(poses_of(6, Placement::kNest),
                    {{0.1, 0.2}, {-0.1, 0.2}, {0.1, 0.0}, {-0.1, 0.0}, {0.1, -0.2}, {-0.1, -0.2}});
  expect_poses_near(poses_of(1, Placement::kNest), {{0.0, 0.0}});
}

TEST(StartPlacement, NoOverlapsFor1To200RobotsInEveryPlacement) {
  for (Placement placement : {Placement::kPaperGrid, Placement::kNest, Placement::kRandom}) {
    for (std::int64_t n = 1; n <= 200; ++n) {
      const auto poses = poses_of(n, placement, 0.2, 14.0, static_cast<std::uint64_t>(n));
      ASSERT_EQ(static_cast<std::int64_t>(poses.size()), n);
      expect_no_overlap_inside(poses, 14.0);
    }
  }
}

TEST(StartPlacement, TouchingGridsAtTheMinimumSpacingAreAccepted) {
  const auto poses = poses_of(64, Placement::kNest, 2.0 * kRobotRadius_m);
  expect_no_overlap_inside(poses, 14.0);
}

TEST(StartPlacement, RandomIsSeededAndGridsDrawNothing) {
  EXPECT_EQ(poses_of(30, Placement::kRandom, 0.2, 8.0, 5)[7].position,
            poses_of(30, Placement::kRandom, 0.2, 8.0, 5)[7].position);
  EXPECT_NE(poses_of(30, Placement::kRandom, 0.2, 8.0, 5)[7].position,
            poses_of(30, Placement::kRandom, 0.2, 8.0, 6)[7].position);
  Rng used(3);
  Rng untouched(3);
  start_poses(16, Placement::kPaperGrid, 0.2, arena_of(14.0), used);
  EXPECT_EQ(used.next_u64(), untouched.next_u64());
}

TEST(StartPlacement, ProblemsAreReported) {
  // Rows of 0.7 m make the NW and NE groups meet at x = 0 (0.1 m apart).
  const auto overlap = start_placement_problem(16, Placement::kPaperGrid, 0.7, arena_of(14.0));
  ASSERT_TRUE(overlap.has_value());
  EXPECT_NE(overlap->find("apart"), std::string::npos) << *overlap;
  // A 2 m arena cannot hold robots at x = +-1.3.
  const auto outside = start_placement_problem(16, Placement::kPaperGrid, 0.2, arena_of(2.0));
  ASSERT_TRUE(outside.has_value());
  EXPECT_NE(outside->find("outside"), std::string::npos) << *outside;
  // 10000 robot disks (227 m^2) do not fit a 5 m arena.
  EXPECT_TRUE(start_placement_problem(10000, Placement::kRandom, 0.2, arena_of(5.0)).has_value());
  EXPECT_TRUE(start_placement_problem(0, Placement::kNest, 0.2, arena_of(14.0)).has_value());
  EXPECT_EQ(start_placement_problem(16, Placement::kPaperGrid, 0.2, arena_of(14.0)), std::nullopt);
  Rng rng(1);
  EXPECT_THROW(start_poses(16, Placement::kPaperGrid, 0.7, arena_of(14.0), rng),
               std::invalid_argument);
  // Passes the area bound (4 m^2 for 150 disks of 0.0227 m^2 = 3.4 m^2) but not packing.
  ASSERT_EQ(start_placement_problem(150, Placement::kRandom, 0.2, arena_of(2.0)), std::nullopt);
  EXPECT_THROW(start_poses(150, Placement::kRandom, 0.2, arena_of(2.0), rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace sf
