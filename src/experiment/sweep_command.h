#pragma once
// `swarmforage sweep FILE --db STORE`: runs a sweep in parallel into the result store,
// resuming it if the store already holds the same sweep.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/runner.h"

namespace sf {

/// A replacement for run_sweep_runs with the same contract (the MPI path, mpi_sweep.h).
using SweepRunsFn = std::function<RunnerStats(
    const SweepSpec&, const std::vector<std::int64_t>&, const RunnerOptions&,
    const std::function<void(FinishedRun&&)>&, const std::function<void()>&)>;

struct SweepOptions {
  std::string file;                        ///< sweep file (TOML)
  std::string db;                          ///< result store (SQLite), created if missing
  int jobs = 0;                            ///< worker threads; 0 = hardware concurrency
  std::optional<std::int64_t> replicates;  ///< replaces [sweep] replicates
  std::vector<std::string> sets;           ///< --set key=value on the base configuration
  bool force_new_sweep = false;            ///< add a sweep to a store that holds another one
  bool quiet = false;                      ///< no progress output (errors and summary remain)
  /// Runs the pending runs; empty = run_sweep_runs on `jobs` threads, or the MPI farm when
  /// an MPI launcher started the process (run_mpi_sweep_command sets it on rank 0).
  SweepRunsFn run_runs;
};

/// Exit status: 0 all runs done, 1 some runs failed or the store failed mid-sweep,
/// 2 bad input (nothing written), 130 interrupted by SIGINT (143 by SIGTERM) — finished
/// runs are kept, run the same command to resume.
int run_sweep_command(const SweepOptions& options);

}  // namespace sf
