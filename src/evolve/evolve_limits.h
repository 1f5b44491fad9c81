#pragma once
// Limits of an evolution, checked while its file is loaded (before any store is opened):
// the largest genome must fit the per-run limits of config_limits.h, and every generation x
// genome x trial together the sweep limit kMaxRobotTicksPerSweep (the same CPU budget).
// Policy: docs/robustness.md.
#include <string>

#include "evolve/evolve_spec.h"
#include "sim/sim_config.h"

namespace sf {

/// Most trials of one generation (population x trials): they are held in memory and stored
/// as rows together, like the runs of a sweep (kMaxSweepRuns).
inline constexpr double kMaxTrialsPerGeneration = 1.0e7;

/// The base configuration with each gene at whichever bound makes `measure` larger, and
/// "'key' = value, ..." for the genes that change it. Robot-ticks and memory grow with each
/// key on its own, always the same way, so this is the largest over every genome.
struct LargestGenome {
  SimConfig config;
  std::string genes;
};
LargestGenome largest_genome(const EvolveSpec& spec, double (*measure)(const SimConfig&));

/// Robots x ticks of the largest trial (at run.max_time_s) x generations x population x
/// trials: an upper bound on the evolution's work.
double evolve_robot_ticks(const EvolveSpec& spec);

/// Throws ConfigError ("file: ...", one line) if a generation has more than
/// kMaxTrialsPerGeneration trials, the largest genome's trial exceeds kMaxRobotTicksPerRun or
/// kMaxRunMemoryBytes, or the evolution kMaxRobotTicksPerSweep.
/// Each gene alone at each bound is checked with validate_config by the parser.
void check_evolve_limits(const EvolveSpec& spec);

}  // namespace sf
