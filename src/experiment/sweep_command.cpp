#include "experiment/sweep_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>
#include <thread>

#include "experiment/bad_input.h"
#include "experiment/file_io.h"
#include "experiment/mpi_sweep.h"
#include "experiment/progress.h"
#include "experiment/runner.h"
#include "experiment/stop_signals.h"
#include "experiment/store.h"
#include "experiment/store_claims.h"
#include "experiment/sweep.h"
#include "sim/simulation.h"

namespace sf {

namespace {

/// Everything checked and opened before the first run starts.
struct PreparedSweep {
  SweepSpec spec;
  std::unique_ptr<ResultStore> store;
  StoredSweep sweep;
  std::vector<std::int64_t> pending;
  int jobs = 1;
};

/// The --db file: a regular file (or none yet) that can be written, not the sweep file, and
/// SQLite if it has any bytes.
void check_db_target(const SweepOptions& options) {
  check_store_target(options.db);
  check_distinct_paths({{"the sweep file", options.file}}, {}, {{"--db", options.db}});
  std::error_code error;
  if (std::filesystem::is_regular_file(options.db, error) &&
      std::filesystem::file_size(options.db, error) > 0 && !error && !has_sqlite_header(options.db))
    throw ConfigError(
        fmt::format("{}: not an SQLite database; refusing to write into it (choose another --db)",
                    quote_input(options.db)));
}

std::vector<std::int64_t> pending_runs(std::int64_t total, const std::vector<std::int64_t>& done) {
  std::vector<std::int64_t> pending;
  std::size_t d = 0;
  for (std::int64_t i = 0; i < total; ++i) {
    while (d < done.size() && done[d] < i) ++d;
    if (d < done.size() && done[d] == i) continue;
    pending.push_back(i);
  }
  return pending;
}

PreparedSweep prepare(const SweepOptions& options) {
  constexpr int kMaxJobs = 1024;  // more threads than this only exhausts the process limits
  if (options.jobs < 0 || options.jobs > kMaxJobs)
    throw ConfigError(
        fmt::format("--jobs {}: expected 0 (all cores) to {} threads", options.jobs, kMaxJobs));
  if (options.db.empty())
    throw ConfigError("--db: expected a store file name, got an empty string");
  PreparedSweep p;
  p.spec = load_sweep_file(options.file, {options.sets, options.replicates});
  validate_sweep_cells(p.spec);
  check_db_target(options);
  p.store = std::make_unique<ResultStore>(options.db);
  p.sweep = p.store->join_or_add_sweep(make_sweep_record(p.spec), options.force_new_sweep);
  p.store->check_sweep(p.sweep, p.spec);
  p.pending = pending_runs(p.spec.run_count(), p.store->done_runs(p.sweep.sweep_id));
  const unsigned cores = std::thread::hardware_concurrency();
  p.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(cores > 0 ? cores : 1);
  return p;
}

std::string describe_failure(const SweepSpec& spec, const FinishedRun& f) {
  const std::string cell = spec.axes.empty() ? "" : describe_cell(spec, f.run.cell_index) + ", ";
  return fmt::format("{}: run {} ({}replicate {}, seed {}) failed: {}", spec.name, f.run.run_index,
                     cell, f.run.replicate, f.run.config.run.seed, f.error);
}

/// Hands out the pending runs as claims in the store (store_claims.h), so that another
/// process on the same store computes other runs. Runs another live process has claimed are
/// looked at again once the rest is handed out (about every second): done by then, they are
/// dropped; their owner gone, they are claimed.
class ClaimFeed {
 public:
  ClaimFeed(ResultStore& store, const StoredSweep& sweep, const std::vector<std::int64_t>& pending)
      : store_(store), sweep_(sweep), candidates_(pending.begin(), pending.end()) {}

  std::vector<std::int64_t> next(std::size_t want, bool& exhausted) {
    std::vector<std::int64_t> runs =
        store_.claim_runs(sweep_, candidates_, want, false, busy_, busy_owner_);
    const auto now = std::chrono::steady_clock::now();
    if (runs.size() < want && candidates_.empty() && !busy_.empty() &&
        now - last_look_ >= std::chrono::seconds(1)) {
      last_look_ = now;
      std::deque<std::int64_t> again(busy_.begin(), busy_.end());
      busy_.clear();
      const auto more =
          store_.claim_runs(sweep_, again, want - runs.size(), true, busy_, busy_owner_);
      busy_.insert(busy_.end(), again.begin(), again.end());
      runs.insert(runs.end(), more.begin(), more.end());
    }
    exhausted = candidates_.empty() && busy_.empty();
    return runs;
  }
  /// Runs left that another process is computing (once nothing else is left).
  std::size_t waiting_for() const { return candidates_.empty() ? busy_.size() : 0; }
  const std::string& other_owner() const { return busy_owner_; }

 private:
  ResultStore& store_;
  const StoredSweep& sweep_;
  std::deque<std::int64_t> candidates_;
  std::vector<std::int64_t> busy_;
  std::string busy_owner_;
  std::chrono::steady_clock::time_point last_look_{};
};

/// Drops this process's claims however the sweep ends (the runs it did not finish are free).
struct ClaimRelease {
  ResultStore& store;
  ~ClaimRelease() {
    try {
      store.release_claims();
    } catch (const StoreError&) {  // the store failed; stale claims of a gone process lapse
    }
  }
};

int summarize(const PreparedSweep& p, const Progress& progress, const RunnerStats& stats,
              int jobs) {
  const auto& name = p.spec.name;
  const std::int64_t total = p.spec.run_count();
  const std::int64_t done = p.store->done_count(p.sweep.sweep_id);
  if (stats.stopped && StopSignals::signal_number() != 0) {
    fmt::print(stderr,
               "{}: interrupted; {}/{} runs done in {}, {} left: run the same command to "
               "resume\n",
               name, done, total, quote_input(p.store->path()), total - done);
    return 128 + StopSignals::signal_number();
  }
  fmt::print(stderr,
             "{}: {}/{} runs done ({} now, {} failed) in {:.1f} s, {:.2f} runs/s on {} "
             "thread(s) -> {}\n",
             name, done, total, progress.finished_now(), progress.failed(), progress.elapsed_s(),
             progress.rate_per_s(), jobs, quote_input(p.store->path()));
  if (progress.failed() > 0) {
    fmt::print(stderr,
               "{}: {} run(s) failed (status 'failed', message in extras.error); run the "
               "same command to retry them\n",
               name, progress.failed());
    return 1;
  }
  if (done < total) {  // failed in another process sharing the store (it said so)
    fmt::print(stderr,
               "{}: {} run(s) are not done (another process on this store stored them as "
               "failed); run the same command to retry them\n",
               name, total - done);
    return 1;
  }
  return 0;
}

/// The MPI farm (or another SweepRunsFn) takes a fixed list: claim every free pending run,
/// run them, and repeat while runs claimed by another process remain.
RunnerStats run_in_rounds(const SweepOptions& options, PreparedSweep& p, ClaimFeed& feed,
                          const RunnerOptions& runner,
                          const std::function<void(FinishedRun&&)>& on_finished,
                          const std::function<void()>& on_idle) {
  RunnerStats total;
  for (;;) {
    bool exhausted = false;
    const std::vector<std::int64_t> runs = feed.next(p.pending.size(), exhausted);
    if (!runs.empty()) {
      const RunnerStats stats = options.run_runs(p.spec, runs, runner, on_finished, on_idle);
      total.finished += stats.finished;
      if (stats.stopped) {
        total.stopped = true;
        return total;
      }
    } else if (exhausted) {
      return total;
    } else {
      for (int i = 0; i < 10 && !StopSignals::requested(); ++i) {
        on_idle();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    if (StopSignals::requested()) {
      total.stopped = true;
      return total;
    }
  }
}

int execute(PreparedSweep& p, const SweepOptions& options) {
  const std::int64_t total = p.spec.run_count();
  if (p.pending.empty()) {
    fmt::print(stderr, "{}: all {} runs already done in {}; nothing to run\n", p.spec.name, total,
               quote_input(p.store->path()));
    return 0;
  }
  const int jobs = static_cast<int>(std::min<std::size_t>(p.jobs, p.pending.size()));
  if (!options.quiet)
    fmt::print(stderr,
               "{}: {} runs ({} cells x {} replicates), {} done, running {} on {} "
               "thread(s) -> {}\n",
               p.spec.name, total, p.spec.cell_count(), p.spec.replicates,
               total - static_cast<std::int64_t>(p.pending.size()), p.pending.size(), jobs,
               quote_input(p.store->path()));
  StopSignals signals;
  Progress progress(p.spec.name, total, total - static_cast<std::int64_t>(p.pending.size()),
                    progress_style_for(stderr, options.quiet));
  ClaimRelease release{*p.store};
  ClaimFeed feed(*p.store, p.sweep, p.pending);
  bool announced_stop = false, announced_wait = false;
  auto on_finished = [&](FinishedRun&& f) {
    p.store->write_run(p.sweep, f.run, f.result, f.error);
    progress.add_finished(!f.error.empty());
    if (!f.error.empty()) progress.message(describe_failure(p.spec, f));
    progress.refresh();
  };
  auto on_idle = [&] {
    p.store->heartbeat_claims();
    if (StopSignals::requested() && !announced_stop) {
      progress.message(
          fmt::format("{}: stopping: finishing the runs in flight (again to abort "
                      "at once; finished runs are kept)",
                      p.spec.name));
      announced_stop = true;
    }
    if (feed.waiting_for() > 0 && !announced_wait && !options.quiet) {
      progress.message(fmt::format(
          "{}: waiting for the last runs, which another swarmforage process ({}) is computing "
          "in {}",
          p.spec.name, describe_claim_owner(feed.other_owner()), quote_input(p.store->path())));
      announced_wait = true;
    }
    progress.refresh();
  };
  const RunnerOptions runner{jobs, &StopSignals::requested(),
                             [](const SimConfig& config) { return simulate(config); }};
  RunnerStats stats;
  try {
    if (options.run_runs) {
      stats = run_in_rounds(options, p, feed, runner, on_finished, on_idle);
    } else {
      const RunFeed next = [&](std::size_t want, bool& exhausted) {
        return feed.next(want, exhausted);
      };
      stats = run_fed_runs(p.spec, next, runner, on_finished, on_idle);
    }
  } catch (const StoreError& e) {  // e.g. disk full: every run stored so far is whole
    progress.clear();
    fmt::print(stderr,
               "{}; the {} runs stored so far are intact: fix that and run the same command to "
               "resume\n",
               e.what(), progress.done());
    return 1;
  }
  progress.clear();
  return summarize(p, progress, stats, jobs);
}

}  // namespace

int run_sweep_command(const SweepOptions& options) {
  if (!options.run_runs && mpi_launched()) return run_mpi_sweep_command(options);
  auto prepared = prepared_or_reported([&] { return prepare(options); });
  if (!prepared) return 2;
  return execute(*prepared, options);
}

}  // namespace sf
