#pragma once
// `swarmforage evolve FILE --db STORE`: evolves the configuration keys listed in an evolve
// file with a genetic algorithm, checkpointing every generation in the store; re-running the
// same command continues from the last finished generation. Trials run on threads, or on MPI
// ranks when an MPI launcher started the process. See docs/evolve.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cluster/mpi_tasks.h"

namespace sf {

struct EvolveOptions {
  std::string file;  ///< evolve file (TOML)
  std::string db;    ///< checkpoint store (SQLite), created if missing
  int jobs = 0;      ///< threads (per MPI rank under MPI); 0 = all cores (shared by the ranks)
  std::optional<std::int64_t> generations;  ///< replaces [evolve] generations (not hashed)
  std::optional<std::int64_t> population;
  std::optional<std::int64_t> trials;
  std::optional<std::int64_t> seed;
  std::vector<std::string> sets;     ///< --set key=value on the base configuration
  std::string best_out;              ///< also write the best genome's TOML fragment here
  bool force_new_evolution = false;  ///< add an evolution to a store that holds another one
  bool quiet = false;                ///< no per-generation progress
};

/// Exit status: 0 done, 1 a trial or the store failed (finished generations are kept),
/// 2 bad input (nothing written), 130/143 interrupted (run the same command to resume).
/// Trials run on `jobs` threads.
int run_evolve_command(const EvolveOptions& options);
/// The same under an MPI launcher: trials on the MPI farm (threads with a single rank); 2 also
/// when MPI cannot be set up. main.cpp picks this or run_evolve_command, once.
int run_mpi_evolve_command(const EvolveOptions& options);

/// The command on a given runner (threads or the MPI farm).
int run_evolve_on(const EvolveOptions& options, TaskRunner& runner);

}  // namespace sf
