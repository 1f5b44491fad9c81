#include "evolve/evolve_limits.h"

#include <fmt/format.h>

#include "config/config_limits.h"

namespace sf {

namespace {

void check_largest_trial(const EvolveSpec& spec) {
  const LargestGenome ticks = largest_genome(spec, robot_ticks);
  if (robot_ticks(ticks.config) > kMaxRobotTicksPerRun)
    throw ConfigError(fmt::format(
        "{}: genes {} together: {:.3g} robot-ticks in one trial, more than the {:.3g} one run "
        "may take; narrow their bounds",
        quote_input(spec.file_path), ticks.genes, robot_ticks(ticks.config), kMaxRobotTicksPerRun));
  const LargestGenome memory = largest_genome(spec, estimated_run_memory_bytes);
  const double bytes = estimated_run_memory_bytes(memory.config);
  if (bytes > kMaxRunMemoryBytes)
    throw ConfigError(fmt::format(
        "{}: genes {} together: one trial would need about {:.3g} GB of memory, more than the "
        "{:.3g} GB limit; narrow their bounds",
        quote_input(spec.file_path), memory.genes, bytes / 1e9, kMaxRunMemoryBytes / 1e9));
}

}  // namespace

LargestGenome largest_genome(const EvolveSpec& spec, double (*measure)(const SimConfig&)) {
  LargestGenome largest{spec.base, ""};
  for (const auto& gene : spec.genes) {
    SimConfig at_min = largest.config, at_max = largest.config;
    set_gene_value(at_min, gene, gene.min);
    set_gene_value(at_max, gene, gene.max);
    const double low = measure(at_min), high = measure(at_max);
    largest.config = high >= low ? at_max : at_min;
    if (low != high)
      largest.genes += fmt::format("{}'{}' = {}", largest.genes.empty() ? "" : ", ", gene.key,
                                   gene_value_text(gene, high >= low ? gene.max : gene.min));
  }
  return largest;
}

double evolve_robot_ticks(const EvolveSpec& spec) {
  return static_cast<double>(spec.generations) * static_cast<double>(spec.population) *
         static_cast<double>(spec.trials) * robot_ticks(largest_genome(spec, robot_ticks).config);
}

void check_evolve_limits(const EvolveSpec& spec) {
  const double trials = static_cast<double>(spec.population) * static_cast<double>(spec.trials);
  if (trials > kMaxTrialsPerGeneration)
    throw ConfigError(fmt::format(
        "{}: a generation of {} genomes x {} trials has {:.3g} trials, more than the {:.3g} "
        "one generation may hold; lower the population or the trials",
        quote_input(spec.file_path), spec.population, spec.trials, trials,
        kMaxTrialsPerGeneration));
  check_largest_trial(spec);
  const double total = evolve_robot_ticks(spec);
  if (total <= kMaxRobotTicksPerSweep) return;
  const std::string genes = largest_genome(spec, robot_ticks).genes;
  throw ConfigError(fmt::format(
      "{}: the evolution's {} runs ({} generations x {} genomes x {} trials) need {:.3g} "
      "robot-ticks (robots x ticks at run.max_time_s{}), more than the {:.3g} limit; lower the "
      "generations, the population, the trials or the run size",
      quote_input(spec.file_path), spec.generations * spec.population * spec.trials,
      spec.generations, spec.population, spec.trials, total,
      genes.empty() ? "" : ", genes " + genes, kMaxRobotTicksPerSweep));
}

}  // namespace sf
