#include "cli/evolve_command.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "cli/bad_input.h"
#include "cli/run_command.h"
#include "cluster/mpi_farm.h"
#include "config/file_io.h"
#include "core/rng.h"
#include "evolve/evolve_eval.h"
#include "evolve/evolve_store.h"
#include "store/store.h"
#include "store/store_claims.h"
#include "store/store_sqlite.h"
#include "sweep/stop_signals.h"

namespace sf {

namespace {

/// A trial's simulation threw: the generation cannot be completed.
class TrialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PreparedEvolution {
  EvolveSpec spec;
  EvolveOverrides overrides;
  std::unique_ptr<EvolveStore> store;
  StoredEvolution evolution;
  std::optional<GenerationRecord> last;  ///< the checkpoint to continue from
};

/// The --db and --best-out files, before the store is opened: writable, an existing store
/// is SQLite, and neither is the evolve file, the other, or one of the store's side files.
void check_targets(const EvolveOptions& options) {
  check_store_target(options.db);
  std::vector<NamedPath> outputs;
  if (!options.best_out.empty()) {
    check_output_file("--best-out", options.best_out);
    outputs.push_back({"--best-out", options.best_out});
  }
  check_distinct_paths({{"the evolve file", options.file}}, {{"the --db store", options.db}},
                       outputs);
  check_distinct_paths({{"the evolve file", options.file}}, {}, {{"--db", options.db}});
  refuse_non_sqlite_store(options.db);
}

PreparedEvolution prepare(const EvolveOptions& options) {
  if (options.jobs < 0)
    throw ConfigError(fmt::format("--jobs {}: expected 0 (all cores) or more", options.jobs));
  PreparedEvolution p;
  p.overrides = {options.sets, options.population, options.generations, options.trials,
                 options.seed};
  p.spec = load_evolve_file(options.file, p.overrides);
  check_targets(options);
  p.store = std::make_unique<EvolveStore>(options.db);
  p.evolution = p.store->join_or_add_evolution(p.spec, options.force_new_evolution);
  p.last = p.store->last_generation(p.evolution.evolution_id, p.spec);
  return p;
}

/// Runs every trial of a generation; nullopt if a stop request cut it short.
std::optional<std::vector<std::vector<TrialResult>>> evaluate(
    TaskRunner& runner, const PreparedEvolution& p, std::int64_t generation,
    const std::vector<Genome>& genomes, const std::vector<std::int64_t>& seeds) {
  const EvolveSpec& spec = p.spec;
  const GenerationJob job{spec.file_path,    spec.file_text, p.overrides,
                          evolve_hash(spec), genomes,        seeds};
  std::vector<std::int64_t> tasks(genomes.size() * seeds.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) tasks[t] = static_cast<std::int64_t>(t);
  const auto trials = static_cast<std::int64_t>(seeds.size());
  std::vector<std::vector<TrialResult>> results(genomes.size(),
                                                std::vector<TrialResult>(seeds.size()));
  RoundCallbacks callbacks;
  callbacks.stop = &StopSignals::requested();
  callbacks.on_idle = [&] { p.store->heartbeat_claim(); };
  callbacks.on_output = [&](TaskOutput&& output) {
    const std::int64_t genome = output.task / trials, trial = output.task % trials;
    if (!output.error.empty())
      throw TrialError(fmt::format("{}: generation {}, genome {}, trial {} (seed {}) failed: {}",
                                   spec.name, generation, genome, trial, seeds[trial],
                                   output.error));
    results[genome][trial] = decode_trial(output.bytes);
  };
  const RoundStats stats = runner.run_round(encode_generation(job), tasks, callbacks);
  if (stats.stopped) return std::nullopt;
  return results;
}

std::vector<double> mean_fitness(const EvolveSpec& spec,
                                 const std::vector<std::vector<TrialResult>>& trials) {
  std::vector<double> fitness;
  for (const auto& genome_trials : trials) {
    double sum = 0.0;
    for (const auto& trial : genome_trials) sum += trial_fitness(spec, trial);
    fitness.push_back(sum / static_cast<double>(genome_trials.size()));
  }
  return fitness;
}

std::string fitness_label(const EvolveSpec& spec) {
  return spec.maximise()
             ? fmt::format("mean delivered within {} s", format_real(spec.base.run.max_time_s))
             : fmt::format("mean completion time in s (censored at {} s)",
                           format_real(spec.base.run.max_time_s));
}

/// One generation: breed (or initialise), evaluate, checkpoint. False if stopped.
bool run_generation(TaskRunner& runner, PreparedEvolution& p, std::int64_t generation, bool quiet) {
  const EvolveSpec& spec = p.spec;
  Rng rng = p.last ? Rng(p.last->rng_state)
                   : Rng(static_cast<std::uint64_t>(spec.seed), StreamPurpose::kEvolve, 0);
  GenerationRecord record;
  record.genomes = p.last ? next_population(spec, p.last->genomes, p.last->fitness, rng)
                          : initial_population(spec, rng);
  record.seeds = trial_seeds(spec, generation);
  const auto start = std::chrono::steady_clock::now();
  auto trials = evaluate(runner, p, generation, record.genomes, record.seeds);
  if (!trials) return false;
  record.trials = std::move(*trials);
  record.fitness = mean_fitness(spec, record.trials);
  record.rng_state = rng.next_u64();
  record.stats = generation_stats(spec, generation, record.genomes, record.fitness);
  record.stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!p.store->write_generation(p.evolution.evolution_id, record)) {
    // Another process stored this generation meanwhile (it held the claim when ours lapsed):
    // the same generation, since an evolution is deterministic; continue from the store.
    p.last = p.store->last_generation(p.evolution.evolution_id, p.spec);
    return true;
  }
  if (!quiet)
    fmt::print(stderr,
               "{}: generation {}/{}: best {:.4g}, mean {:.4g}, sd {:.3g}, diversity {:.3f} "
               "({} genomes x {} trials, {:.1f} s)\n",
               spec.name, generation, spec.generations - 1, record.stats.best_fitness,
               record.stats.mean_fitness, record.stats.stdev_fitness, record.stats.diversity,
               spec.population, spec.trials, record.stats.wall_s);
  record.trials.clear();
  p.last = std::move(record);
  return true;
}

int report_best(const PreparedEvolution& p, const EvolveOptions& options) {
  const GenerationRecord& last = *p.last;
  const auto best = static_cast<std::size_t>(last.stats.best_index);
  const std::string toml =
      genome_toml(p.spec, last.genomes[best],
                  {fmt::format("swarmforage evolve {} (hash {}): best genome of generation {}",
                               p.spec.name, p.evolution.evolve_hash, last.stats.generation),
                   fmt::format("fitness {} = {} over {} trials", format_real(last.fitness[best]),
                               fitness_label(p.spec), p.spec.trials)});
  fmt::print("{}", toml);
  std::fflush(stdout);
  if (options.best_out.empty()) return 0;
  try {
    write_output_file(options.best_out, toml);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
  return 0;
}

/// Drops this process's claim however the command ends.
struct ClaimRelease {
  EvolveStore& store;
  ~ClaimRelease() {
    try {
      store.release_claims();
    } catch (const StoreError&) {  // the store failed; a gone process's claim lapses
    }
  }
};

/// Waits while another live process runs this evolution in the same store (it is one
/// sequence of generations: two processes would compute the same ones). False if stopped.
bool claim_or_wait(PreparedEvolution& p, bool quiet) {
  std::string owner;
  bool announced = false;
  while (!p.store->claim_evolution(p.evolution.evolution_id, owner)) {
    if (!announced && !quiet)
      fmt::print(stderr,
                 "{}: waiting: another swarmforage process ({}) is running this evolution in {}\n",
                 p.spec.name, describe_claim_owner(owner), quote_input(p.store->path()));
    announced = true;
    for (int i = 0; i < 10; ++i) {
      if (StopSignals::requested()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (announced) p.last = p.store->last_generation(p.evolution.evolution_id, p.spec);
  return true;
}

int execute(TaskRunner& runner, PreparedEvolution& p, const EvolveOptions& options) {
  const EvolveSpec& spec = p.spec;
  StopSignals signals;
  ClaimRelease release{*p.store};
  if (!claim_or_wait(p, options.quiet)) {
    fmt::print(stderr, "{}: interrupted while waiting; nothing was computed\n", spec.name);
    return 128 + (StopSignals::signal_number() != 0 ? StopSignals::signal_number() : SIGINT);
  }
  const std::int64_t first = p.last ? p.last->stats.generation + 1 : 0;
  if (first >= spec.generations && !options.quiet)
    fmt::print(stderr, "{}: generations 0..{} already done in {}; nothing to run\n", spec.name,
               first - 1, quote_input(p.store->path()));
  else if (!options.quiet)
    fmt::print(stderr,
               "{}: {} genes, population {}, {} trials per genome, fitness = {}; generations "
               "{}..{} of {} on {} -> {}\n",
               spec.name, spec.genes.size(), spec.population, spec.trials, fitness_label(spec),
               first, spec.generations - 1, spec.generations, runner.describe(),
               quote_input(p.store->path()));
  for (std::int64_t generation = first; generation < spec.generations; ++generation) {
    if (StopSignals::requested() || !run_generation(runner, p, generation, options.quiet)) {
      fmt::print(stderr,
                 "{}: interrupted in generation {}; generations 0..{} are kept in {}: run the "
                 "same command to resume\n",
                 spec.name, generation, generation - 1, quote_input(p.store->path()));
      return 128 + (StopSignals::signal_number() != 0 ? StopSignals::signal_number() : SIGINT);
    }
  }
  if (!p.last) return 0;
  return report_best(p, options);
}

int default_threads() {
  const unsigned cores = std::thread::hardware_concurrency();
  return static_cast<int>(cores > 0 ? cores : 1);
}

}  // namespace

int run_evolve_on(const EvolveOptions& options, TaskRunner& runner) {
  auto prepared = prepared_or_reported([&] { return prepare(options); });
  if (!prepared) return 2;
  try {
    return execute(runner, *prepared, options);
  } catch (const StoreError& e) {
    fmt::print(stderr, "{}\n", e.what());
  } catch (const TrialError& e) {
    fmt::print(stderr, "{}\n", e.what());
  } catch (const ConfigError& e) {  // a genome the configuration layer rejects
    fmt::print(stderr, "{}\n", e.what());
  }
  return 1;
}

int run_evolve_command(const EvolveOptions& options) {
  ThreadTaskRunner threads(options.jobs > 0 ? options.jobs : default_threads(), evolve_task_fn);
  return run_evolve_on(options, threads);
}

int run_mpi_evolve_command(const EvolveOptions& options) {
  return run_mpi_job(options.jobs, evolve_task_fn, [&](TaskRunner* farm) {
    if (farm != nullptr) return run_evolve_on(options, *farm);
    return run_evolve_command(options);  // a single rank: threads
  });
}

}  // namespace sf
