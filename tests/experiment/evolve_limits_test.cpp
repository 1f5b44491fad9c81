// Limits of an evolution (evolve_limits.h): the whole evolution against the sweep's
// robot-tick limit, the largest genome against the per-run limits, the base configuration
// against config_problem; every refusal is one line naming the file.
#include "evolve/evolve_limits.h"

#include <gtest/gtest.h>

#include <string>

#include "config/config_limits.h"

namespace sf {
namespace {

/// An evolve file: 6 robots x `max_time_s` s x 16 ticks/s per trial, one gene on top of
/// `genes` (TOML [[evolve.genes]] tables).
std::string evolve_text(std::int64_t generations, std::int64_t population, std::int64_t trials,
                        double max_time_s = 600.0, const std::string& genes = "") {
  return "[swarm]\nrobots = 6\nplacement = \"random\"\n[arena]\nsize_m = 100.0\n"
         "[resources]\ncount = 32\n[run]\nticks_per_second = 16\nmax_time_s = " +
         std::to_string(max_time_s) + "\n[evolve]\ngenerations = " + std::to_string(generations) +
         "\npopulation = " + std::to_string(population) + "\ntrials = " + std::to_string(trials) +
         "\n[[evolve.genes]]\nkey = \"cpfa.prob_return_to_nest\"\nmin = 0.0\nmax = 0.5\n" + genes;
}

std::string error_of(const std::string& text, const EvolveOverrides& overrides = {}) {
  try {
    parse_evolve_text(text, "dir/e.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(EvolveLimits, TotalWorkIsGenerationsTimesPopulationTimesTrialsTimesRobotTicks) {
  const EvolveSpec spec = parse_evolve_text(evolve_text(10, 20, 3, 600.0), "e.toml");
  EXPECT_DOUBLE_EQ(evolve_robot_ticks(spec), 10.0 * 20 * 3 * (6 * 600.0 * 16));
}

TEST(EvolveLimits, TotalWorkOverTheSweepLimitIsRefused) {
  // 1000 x 1000 x 500 runs x 6 x 3600 x 16 robot-ticks = 1.7e14 > 1e14.
  const std::string message = error_of(evolve_text(1000, 1000, 500, 3600.0));
  EXPECT_TRUE(contains(message,
                       "dir/e.toml: the evolution's 500000000 runs (1000 generations x 1000 "
                       "genomes x 500 trials) need 1.73e+14 robot-ticks"))
      << message;
  EXPECT_TRUE(contains(message, "more than the 1e+14 limit")) << message;
  EXPECT_FALSE(contains(message, "\n"));
  // Half the trials: within the limit; unless a gene may double the robots.
  EXPECT_EQ(error_of(evolve_text(1000, 1000, 250, 3600.0)), "");
  const std::string gene = "[[evolve.genes]]\nkey = \"swarm.robots\"\nmin = 1\nmax = 12\n";
  const std::string with_gene = error_of(evolve_text(1000, 1000, 250, 3600.0, gene));
  EXPECT_TRUE(contains(with_gene,
                       "need 1.73e+14 robot-ticks (robots x ticks at run.max_time_s, "
                       "genes 'swarm.robots' = 12)"))
      << with_gene;
}

TEST(EvolveLimits, CommandLineOverridesCountToo) {
  const std::string text = evolve_text(10, 20, 3);
  EXPECT_EQ(error_of(text), "");
  const std::string message = error_of(text, {{}, 1'000, 1'000'000, 1'000, {}});
  EXPECT_TRUE(contains(message, "the evolution's 1000000000000 runs")) << message;
  // One generation's trials are held and stored together: at most 10^7.
  const std::string generation = error_of(text, {{}, 100'000, 1, 100'000, {}});
  EXPECT_TRUE(contains(generation, "a generation of 100000 genomes x 100000 trials has 1e+10"))
      << generation;
  EXPECT_TRUE(contains(error_of(text, {{"run.max_time_s=10000000"}, 1000, 100, 100, {}}),
                       "robot-ticks (robots x ticks at run.max_time_s)"));
}

TEST(EvolveLimits, LargestGenomeTakesEachGeneAtItsLargerBound) {
  const std::string genes =
      "[[evolve.genes]]\nkey = \"swarm.robots\"\nmin = 1\nmax = 200\n"
      "[[evolve.genes]]\nkey = \"run.max_time_s\"\nmin = 60\nmax = 1200\n"
      "[[evolve.genes]]\nkey = \"gpfa.cell_size_m\"\nmin = 0.5\nmax = 2.0\n";
  const EvolveSpec spec = parse_evolve_text(evolve_text(2, 4, 1, 600.0, genes), "e.toml");
  const LargestGenome ticks = largest_genome(spec, robot_ticks);
  EXPECT_EQ(ticks.config.swarm.robots, 200);
  EXPECT_DOUBLE_EQ(ticks.config.run.max_time_s, 1200.0);
  EXPECT_EQ(ticks.genes, "'swarm.robots' = 200, 'run.max_time_s' = 1200.0");
  EXPECT_DOUBLE_EQ(evolve_robot_ticks(spec), 2.0 * 4 * 1 * (200 * 1200.0 * 16));
  // Memory of a GPFA run grows as the cells shrink: the smaller bound is the larger genome.
  EvolveSpec gpfa = spec;
  gpfa.base.swarm.algorithm = algorithm_index("gpfa");
  gpfa.base.params<GpfaParams>().grid =
      GpfaGrid::kFixedSize;  // gpfa.cell_size_m sizes the fixed-size grid only
  const LargestGenome memory = largest_genome(gpfa, estimated_run_memory_bytes);
  EXPECT_EQ(memory.config.swarm.robots, 200);
  EXPECT_DOUBLE_EQ(memory.config.params<GpfaParams>().cell_size_m, 0.5);
  EXPECT_DOUBLE_EQ(memory.config.run.max_time_s, 1200.0);  // no effect on memory: the max
  EXPECT_EQ(memory.genes, "'swarm.robots' = 200, 'gpfa.cell_size_m' = 0.5");
}

TEST(EvolveLimits, GenesTogetherOverThePerRunLimitAreRefused) {
  // Each gene alone passes (2000 x 600 s, 6 x 10^7 s); together 3.2e11 > 2e11 robot-ticks.
  const std::string genes =
      "[[evolve.genes]]\nkey = \"swarm.robots\"\nmin = 1\nmax = 2000\n"
      "[[evolve.genes]]\nkey = \"run.max_time_s\"\nmin = 60\nmax = 10000000\n";
  const std::string message = error_of(evolve_text(2, 4, 1, 600.0, genes));
  EXPECT_TRUE(contains(message,
                       "dir/e.toml: genes 'swarm.robots' = 2000, 'run.max_time_s' = 1e+07 "
                       "together: 3.2e+11 robot-ticks in one trial, more than the 2e+11"))
      << message;
}

TEST(EvolveLimits, GenesTogetherOverTheMemoryLimitAreRefused) {
  // ARPC memories: robots x lambda points of 16 B; 2000 x 100000 alone is 3.2 GB.
  std::string text = evolve_text(2, 4, 1, 600.0,
                                 "[[evolve.genes]]\nkey = \"swarm.robots\"\nmin = 1\nmax = 2000\n"
                                 "[[evolve.genes]]\nkey = \"arpc.lambda\"\nmin = 5\nmax = "
                                 "100000\n");
  text.replace(text.find("robots = 6"), 10, "robots = 6\nalgorithm = \"arpc\"");
  const std::string message = error_of(text);
  EXPECT_TRUE(contains(message,
                       "dir/e.toml: genes 'swarm.robots' = 2000, 'arpc.lambda' = 100000 "
                       "together: one trial would need about"))
      << message;
}

TEST(EvolveLimits, BaseConfigurationMeetsThePerRunLimits) {
  const std::string message =
      error_of(evolve_text(2, 4, 1),
               {{"swarm.robots=100", "run.max_time_s=10000000", "run.ticks_per_second=1000"},
                {},
                {},
                {},
                {}});
  EXPECT_TRUE(contains(message,
                       "dir/e.toml: keys 'swarm.robots' x 'run.max_time_s' x "
                       "'run.ticks_per_second': 1e+12 robot-ticks"))
      << message;
}

}  // namespace
}  // namespace sf
