#pragma once
// Evaluating a generation: every genome runs the same `trials` seeds (common random numbers),
// as tasks of one round (mpi_tasks.h) on threads or MPI ranks. A task is one trial; its
// result is a few counters; fitness is aggregated on the calling rank in task order, so it
// never depends on where or in which order trials ran.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cluster/mpi_tasks.h"
#include "evolve/evolve_ga.h"
#include "evolve/evolve_spec.h"

namespace sf {

struct TrialResult {
  std::int64_t collected = 0;
  std::int64_t picked_up = 0;
  std::optional<double> completion_s;  ///< last delivery, if every resource was delivered
  double sim_time_s = 0.0;
};

/// Seed of trial `trial` of generation `generation` (the same for every genome), in [0, 2^63).
std::int64_t trial_seed(const EvolveSpec& spec, std::int64_t generation, std::int64_t trial);
std::vector<std::int64_t> trial_seeds(const EvolveSpec& spec, std::int64_t generation);

/// The base configuration with the genome's values and run.seed = seed.
SimConfig genome_config(const EvolveSpec& spec, const Genome& genome, std::int64_t seed);

/// Delivered resources, or the completion time (the time limit run.max_time_s when the run
/// did not deliver everything: censored runs count as the limit).
double trial_fitness(const EvolveSpec& spec, const TrialResult& trial);

/// What workers need for one generation; they rebuild the spec from the file text.
struct GenerationJob {
  std::string file_path;
  std::string file_text;
  EvolveOverrides overrides;
  std::string evolve_hash;
  std::vector<Genome> genomes;
  std::vector<std::int64_t> seeds;  ///< one per trial
};

std::string encode_generation(const GenerationJob& job);
GenerationJob decode_generation(std::string_view bytes);

/// RoundFactory for generation payloads: task t = genome t / trials, trial t % trials.
TaskFn evolve_task_fn(const std::string& payload);

/// The genome as a TOML fragment ready to paste into an experiment file: `comment` lines
/// (each prefixed "# "), then one [section] per section of the genes, in gene order.
std::string genome_toml(const EvolveSpec& spec, const Genome& genome,
                        const std::vector<std::string>& comment);

std::string encode_trial(const TrialResult& trial);
TrialResult decode_trial(std::string_view bytes);

}  // namespace sf
