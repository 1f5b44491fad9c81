#pragma once
// Parallel runner for a sweep: worker threads take runs from a queue in run_index order,
// simulate them and pass the results to the calling thread, which is the only one that
// touches the store. Results are independent of the thread count (each run is a pure
// function of its configuration); only wall_s and the completion order vary.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/run_result.h"
#include "sweep/sweep.h"

namespace sf {

/// A run as it leaves a worker. `error` non-empty: the simulation threw (result is empty).
struct FinishedRun {
  SweepRun run;
  RunResult result;  ///< wall_s set by the runner
  std::string error;
};

using SimulateFn = std::function<RunResult(const SimConfig&)>;

struct RunnerOptions {
  int jobs = 1;                                ///< worker threads (capped at the pending runs)
  const std::atomic<bool>* stop = nullptr;     ///< once true, no further run is started
  SimulateFn simulate;                         ///< the simulator (sf::simulate in production)
  std::chrono::milliseconds idle_period{100};  ///< on_idle is called at least this often
};

struct RunnerStats {
  std::int64_t finished = 0;  ///< results passed to on_finished
  bool stopped = false;       ///< true if the stop flag left some pending runs unstarted
};

/// Hands out the runs to start, on the calling thread: up to `want` run indices (fewer, or
/// none, when no run is free just now, e.g. another process computes them); sets `exhausted`
/// once no further run will ever come.
using RunFeed = std::function<std::vector<std::int64_t>(std::size_t want, bool& exhausted)>;

/// Runs what `feed` hands out on opts.jobs threads, asking it for more whenever fewer runs
/// are queued than there are threads; otherwise as run_sweep_runs. stopped = the stop flag
/// (or a failure) ended it before the feed was exhausted.
RunnerStats run_fed_runs(const SweepSpec& spec, const RunFeed& feed, const RunnerOptions& opts,
                         const std::function<void(FinishedRun&&)>& on_finished,
                         const std::function<void()>& on_idle = {});

/// Runs `pending` (run indices of `spec`, in the order they should start) on opts.jobs
/// threads. on_finished is called on this thread, once per run, in completion order;
/// on_idle at least every idle_period. If on_finished throws, no further run starts, the
/// runs in flight are finished and discarded, and the exception is rethrown.
RunnerStats run_sweep_runs(const SweepSpec& spec, const std::vector<std::int64_t>& pending,
                           const RunnerOptions& opts,
                           const std::function<void(FinishedRun&&)>& on_finished,
                           const std::function<void()>& on_idle = {});

}  // namespace sf
