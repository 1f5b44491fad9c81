// The noise section in whole runs: localisation readings, detection misses, keys at 0 changing
// nothing, determinism, and the nest storing what the robots report (noisy positions).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/result_json.h"
#include "sim/simulation.h"
#include "sim/world_state.h"
#include "world/resource_sensor.h"

namespace sf {
namespace {

constexpr int kSamples = 10'000;

SimConfig small_run(int algorithm) {
  SimConfig c;
  c.swarm.algorithm = algorithm;
  c.swarm.robots = 8;
  c.swarm.placement = Placement::kNest;
  c.arena.size_m = 4.0;
  c.resources.count = 16;
  c.run.max_time_s = 600.0;
  return c;
}

std::string result_of(const SimConfig& c) { return run_result_json(c, simulate(c)); }

/// Every key of the section and a value that surely changes a small run.
const std::vector<std::pair<std::string, double>>& noisy_values() {
  static const std::vector<std::pair<std::string, double>> values = {
      {"position_sigma_m", 0.05},          {"heading_sigma_rad", 0.05},
      {"drive_error_sigma", 0.1},          {"turn_error_sigma", 0.1},
      {"wheel_slip_sigma", 0.05},          {"proximity_sigma", 0.1},
      {"proximity_miss_probability", 0.3}, {"detection_miss_probability", 0.3}};
  return values;
}

TEST(Noise, EveryKeyAtZeroGivesTheIdenticalRun) {
  std::string zeros = "[noise]\n";
  for (const auto& [key, value] : noisy_values()) zeros += key + " = 0.0\n";
  for (const char* algorithm : {"cpfa", "gpfa", "arpc", "ddsa"}) {
    const std::string text = "[swarm]\nalgorithm = \"" + std::string(algorithm) +
                             "\"\nrobots = 8\nplacement = \"nest\"\n[arena]\nsize_m = 4.0\n"
                             "[resources]\ncount = 16\n[run]\nmax_time_s = 600.0\n";
    const SimConfig without = parse_config_text(text, "without.toml");
    const SimConfig with = parse_config_text(text + zeros, "with.toml");
    EXPECT_EQ(config_hash(without), config_hash(with)) << algorithm;
    EXPECT_EQ(result_of(without), result_of(with)) << algorithm;
  }
}

TEST(Noise, EveryKeyChangesARun) {
  const SimConfig base = small_run(algorithm_index("cpfa"));
  const std::string exact = result_of(base);
  for (const auto& [key, value] : noisy_values()) {
    SimConfig c = base;
    set_config_value(c, "noise." + key, value, "test");
    EXPECT_NE(result_of(c), exact) << key;
  }
}

TEST(Noise, RunsAreAFunctionOfConfigAndSeed) {
  SimConfig c = small_run(algorithm_index("arpc"));
  for (const auto& [key, value] : noisy_values()) set_config_value(c, "noise." + key, value, "t");
  const std::string a = result_of(c);
  EXPECT_EQ(result_of(c), a);
  c.run.seed = 2;
  EXPECT_NE(result_of(c), a);
}

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments moments(const std::vector<double>& xs) {
  Moments m;
  for (const double x : xs) m.mean += x;
  m.mean /= static_cast<double>(xs.size());
  for (const double x : xs) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(xs.size() - 1));
  return m;
}

TEST(Noise, LocalisationReadingsHaveTheConfiguredErrorOneReadingPerTick) {
  SimConfig c = small_run(algorithm_index("cpfa"));
  c.noise.position_sigma_m = 0.05;
  c.noise.heading_sigma_rad = 0.02;
  WorldState world(c);
  std::vector<double> dx, dy, dh;
  for (int k = 0; k < kSamples; ++k) {
    world.advance_clock();  // the bodies stay put: only the reading changes
    const SensedPose pose = world.sensed_pose(3);
    const SensedPose again = world.sensed_pose(3);
    ASSERT_EQ(pose.position, again.position);  // one reading per tick
    dx.push_back(pose.position.x - world.positions[3].x);
    dy.push_back(pose.position.y - world.positions[3].y);
    dh.push_back(pose.heading_rad - world.headings_rad[3]);
  }
  for (const auto& [errors, sigma] :
       {std::pair{dx, 0.05}, std::pair{dy, 0.05}, std::pair{dh, 0.02}}) {
    const Moments m = moments(errors);
    EXPECT_NEAR(m.mean, 0.0, 4.0 * sigma / std::sqrt(kSamples));
    EXPECT_NEAR(m.sd, sigma, 0.03 * sigma);
  }
}

TEST(Noise, LocalisationIsExactWhenOffAndDiffersBetweenSeeds) {
  SimConfig c = small_run(algorithm_index("cpfa"));
  WorldState exact(c);
  exact.advance_clock();
  EXPECT_EQ(exact.sensed_pose(0).position, exact.positions[0]);
  c.noise.position_sigma_m = 0.01;
  WorldState one(c);
  c.run.seed = 2;
  WorldState two(c);
  one.advance_clock();
  two.advance_clock();
  ASSERT_EQ(one.positions[0], two.positions[0]);  // the nest grid does not depend on the seed
  EXPECT_NE(one.sensed_pose(0).position, two.sensed_pose(0).position);
}

TEST(Noise, DetectionMissesFollowTheirProbability) {
  const std::vector<Vec2> food = {{0.5, 0.5}};
  UniformGrid grid;
  grid.rebuild(food, 0.5, {{-2, -2}, {2, 2}});
  const ResourceSensor sensor(grid);
  Rng rng(3, StreamPurpose::kDetectionNoise, 0);
  const ResourceScan scan(sensor, {0.5, 0.55}, &rng, 0.25);
  int misses = 0;
  for (int k = 0; k < kSamples; ++k) misses += scan.first_within(0.13) < 0;
  const double sd = std::sqrt(kSamples * 0.25 * 0.75);
  EXPECT_NEAR(misses, 0.25 * kSamples, 4.0 * sd);
  // Nothing in range: nothing found and nothing drawn; the density count is exact.
  Rng before = rng;
  EXPECT_LT(ResourceScan(sensor, {-1.0, -1.0}, &rng, 0.25).first_within(0.13), 0);
  EXPECT_EQ(rng.next_u64(), before.next_u64());
  EXPECT_EQ(scan.count_within(0.5), 1);
  EXPECT_EQ(ResourceScan(sensor, {0.5, 0.55}).first_within(0.13), 0);
}

/// Distance from each pheromone point a CPFA run lays to the nearest true robot position at a
/// pickup (pheromones sit at the site-fidelity point the robot reported at its pickup).
std::vector<double> pheromone_offsets_m(const SimConfig& c) {
  std::vector<Vec2> pheromones;
  RunHooks hooks;
  hooks.sample_every_ticks = 1;
  hooks.on_sample = [&](const Snapshot& s) {
    for (const Layer& layer : s.layers)
      for (const LayerPoint& p : layer.points) pheromones.push_back(p.position);
  };
  const RunResult r = simulate(c, &hooks);
  std::vector<double> offsets;
  for (const Vec2 p : pheromones) {
    double best = std::numeric_limits<double>::infinity();
    for (const ResourceEvent& e : r.events)
      if (e.kind == EventKind::kPickup) best = std::min(best, distance(p, e.position));
    offsets.push_back(best);
  }
  return offsets;
}

TEST(Noise, TheNestStoresTheNoisyPositionsRobotsReport) {
  SimConfig c = small_run(algorithm_index("cpfa"));
  c.resources.distribution = Distribution::kClustered;
  c.resources.count = 32;
  const std::vector<double> exact = pheromone_offsets_m(c);
  ASSERT_FALSE(exact.empty());
  for (const double d : exact) EXPECT_EQ(d, 0.0);  // at the pickup position, exactly
  c.noise.position_sigma_m = 0.05;
  const std::vector<double> noisy = pheromone_offsets_m(c);
  ASSERT_FALSE(noisy.empty());
  int offset = 0;
  for (const double d : noisy) {
    offset += d > 1e-9;
    EXPECT_LT(d, 6.0 * 0.05);  // the reading's error, not some other point
  }
  EXPECT_EQ(offset, static_cast<int>(noisy.size()));
}

}  // namespace
}  // namespace sf
