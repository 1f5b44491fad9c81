#pragma once
// `swarmforage sweep FILE --db STORE`: runs a sweep in parallel into the result store,
// resuming it if the store already holds the same sweep.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sweep/runner.h"

namespace sf {

/// A replacement for run_sweep_runs with the same contract (the MPI path, mpi_sweep.h).
using SweepRunsFn = std::function<RunnerStats(
    const SweepSpec&, const std::vector<std::int64_t>&, const RunnerOptions&,
    const std::function<void(FinishedRun&&)>&, const std::function<void()>&)>;

struct SweepOptions {
  std::string file;  ///< sweep file (TOML)
  /// The sweep file's text, given directly (the Python module's sweep of a dict); `file` then
  /// only names it (the store's file_path, the default sweep name) and is not read.
  std::optional<std::string> text;
  std::string db;                          ///< result store (SQLite), created if missing
  int jobs = 0;                            ///< worker threads; 0 = hardware concurrency
  std::optional<std::int64_t> replicates;  ///< replaces [sweep] replicates
  std::vector<std::string> sets;           ///< --set key=value on the base configuration
  bool force_new_sweep = false;            ///< add a sweep to a store that holds another one
  bool allow_other_build = false;          ///< resume a sweep that another build started
  bool quiet = false;                      ///< no progress output (errors and summary remain)
  /// Check everything and print the run matrix, the runs the store already holds and the
  /// work left to stdout; write nothing (not even a new store).
  bool dry_run = false;
  /// Runs the pending runs; empty = run_sweep_runs on `jobs` threads (run_mpi_sweep_command
  /// sets the MPI farm here on rank 0; main.cpp picks one of the two commands, once).
  SweepRunsFn run_runs;
};

/// Exit status: 0 all runs done, 1 some runs failed or the store failed mid-sweep,
/// 2 bad input (nothing written), 130 interrupted by SIGINT (143 by SIGTERM) — finished
/// runs are kept, run the same command to resume.
int run_sweep_command(const SweepOptions& options);

struct SweepOutcome {
  int status = 0;              ///< as run_sweep_command's exit status (never 2)
  std::int64_t sweep_id = -1;  ///< the sweep's id in the store
};

/// run_sweep_command on this process's threads (never the MPI farm), bad input thrown
/// (ConfigError, StoreError) rather than reported: the Python module's sweep().
SweepOutcome run_sweep(const SweepOptions& options);

}  // namespace sf
