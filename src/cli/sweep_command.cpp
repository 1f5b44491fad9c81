#include "cli/sweep_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>
#include <thread>

#include "cli/bad_input.h"
#include "config/config_limits.h"
#include "config/file_io.h"
#include "sim/simulation.h"
#include "store/store.h"
#include "store/store_claims.h"
#include "sweep/progress.h"
#include "sweep/runner.h"
#include "sweep/stop_signals.h"
#include "sweep/sweep.h"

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
  if (!options.text)
    check_distinct_paths({{"the sweep file", options.file}}, {}, {{"--db", options.db}});
  refuse_non_sqlite_store(options.db);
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

int job_count(const SweepOptions& options) {
  const unsigned cores = std::thread::hardware_concurrency();
  return options.jobs > 0 ? options.jobs : static_cast<int>(cores > 0 ? cores : 1);
}

/// The sweep file read and checked, and the --db target checked (nothing opened yet).
SweepSpec checked_spec(const SweepOptions& options) {
  constexpr int kMaxJobs = 1024;  // more threads than this only exhausts the process limits
  if (options.jobs < 0 || options.jobs > kMaxJobs)
    throw ConfigError(
        fmt::format("--jobs {}: expected 0 (all cores) to {} threads", options.jobs, kMaxJobs));
  if (options.db.empty())
    throw ConfigError("--db: expected a store file name, got an empty string");
  const SweepOverrides overrides{options.sets, options.replicates};
  SweepSpec spec = options.text ? parse_sweep_text(*options.text, options.file, overrides)
                                : load_sweep_file(options.file, overrides);
  validate_sweep_cells(spec);
  check_db_target(options);
  return spec;
}

/// "850 kB", "12 MB", "3.4 GB".
std::string format_bytes(double bytes) {
  if (bytes < 1e6) return fmt::format("{:.0f} kB", std::ceil(bytes / 1e3));
  if (bytes < 1e9) return fmt::format("{:.0f} MB", bytes / 1e6);
  return fmt::format("{:.1f} GB", bytes / 1e9);
}

/// At most this many cells are listed by --dry-run (the rest are counted).
constexpr std::int64_t kDryRunCells = 1000;

/// --dry-run: what the sweep would do, to `out`; reads the store (if any) without writing.
void dry_run(const SweepOptions& options, std::FILE* out) {
  const SweepSpec spec = checked_spec(options);
  const SweepRecord record = make_sweep_record(spec);
  SweepPreview preview = preview_sweep(options.db, spec);
  if (options.force_new_sweep && preview.extends_from > 0) {  // a new sweep, not an extension
    preview.same_index = -1;
    preview.extends_from = 0;
    preview.done.clear();
    preview.done_wall_s = 0.0;
  }
  if (preview.same_index < 0 && !preview.sweeps.empty() && !options.force_new_sweep)
    throw ConfigError(
        other_sweep_message(options.db, preview.sweeps, record, preview.more_replicates));
  const std::int64_t total = spec.run_count();
  const auto done = static_cast<std::int64_t>(preview.done.size()), todo = total - done;
  std::string text = fmt::format("{}: dry run, nothing written; sweep hash {}, seed {}\n",
                                 spec.name, record.sweep_hash, spec.seed);
  text += fmt::format("{}: {} cells x {} replicates = {} runs\n", spec.name, spec.cell_count(),
                      spec.replicates, total);
  std::vector<double> cell_work;
  double work_all = 0.0, work_done = 0.0, memory = 0.0;
  for (std::int64_t cell = 0; cell < spec.cell_count(); ++cell) {
    const SimConfig config = cell_config(spec, cell);
    cell_work.push_back(estimated_run_work(config));
    work_all += cell_work.back() * static_cast<double>(spec.replicates);
    memory = std::max(memory, estimated_run_memory_bytes(config));
    if (!spec.axes.empty() && cell < kDryRunCells)
      text += fmt::format("  cell {}: {} ({:.3g} robot-ticks per run)\n", cell,
                          describe_cell(spec, cell), cell_work.back());
  }
  if (spec.cell_count() > kDryRunCells)
    text += fmt::format("  ... and {} more cells\n", spec.cell_count() - kDryRunCells);
  for (const std::int64_t index : preview.done)
    if (index >= 0 && index < total)
      work_done += cell_work[static_cast<std::size_t>(index / spec.replicates)];
  const double work_left = std::max(work_all - work_done, 0.0);
  const std::string where = preview.extends_from > 0
                                ? fmt::format("stored with {} replicates, extended to {}",
                                              preview.extends_from, spec.replicates)
                            : preview.same_index >= 0 ? "stored"
                            : preview.store_exists    ? "new sweep in this store"
                                                      : "new store";
  text += fmt::format("{}: {} runs already done in {} ({}), {} to run\n", spec.name, done,
                      quote_input(options.db), where, todo);
  const int jobs = static_cast<int>(std::max<std::int64_t>(
      1, std::min<std::int64_t>(job_count(options), std::max<std::int64_t>(todo, 1))));
  text += fmt::format(
      "{}: work left about {:.3g} robot-ticks; peak memory about {} per thread, {} on {} "
      "thread(s)\n",
      spec.name, work_left, format_bytes(memory), format_bytes(memory * jobs), jobs);
  if (done > 0 && preview.done_wall_s > 0.0 && work_done > 0.0) {
    const double cpu_s = preview.done_wall_s / work_done * work_left;
    text +=
        fmt::format("{}: CPU time left about {} (at the stored runs' speed), {} on {} thread(s)\n",
                    spec.name, format_duration(cpu_s), format_duration(cpu_s / jobs), jobs);
  } else if (todo > 0) {
    text += fmt::format("{}: CPU time: no stored run to time yet\n", spec.name);
  }
  if (spec.timeseries_every_s > 0.0 && todo > 0) {
    const std::int64_t rows = timeseries_max_samples(
        spec.timeseries_every_s, spec.base.run.max_time_s, spec.base.run.ticks_per_second);
    text += fmt::format(
        "{}: time series: at most {} more in the store\n", spec.name,
        format_bytes(static_cast<double>(rows) * kTimeSeriesRowBytes * static_cast<double>(todo)));
  }
  fmt::print(out, "{}", text);
  std::fflush(out);
}

PreparedSweep prepare(const SweepOptions& options) {
  PreparedSweep p;
  p.spec = checked_spec(options);
  p.store = std::make_unique<ResultStore>(options.db);
  std::int64_t extended_from = 0;
  p.sweep = p.store->join_or_add_sweep(p.spec, options.force_new_sweep, &extended_from);
  if (extended_from > 0 && !options.quiet)
    fmt::print(stderr, "{}: extended from {} to {} replicates ({} more runs) in {}\n", p.spec.name,
               extended_from, p.spec.replicates,
               p.spec.cell_count() * (p.spec.replicates - extended_from), quote_input(options.db));
  p.store->check_sweep(p.sweep, p.spec);
  p.pending = pending_runs(p.spec.run_count(), p.store->done_runs(p.sweep.sweep_id));
  if (!p.pending.empty()) {
    const std::string warning = p.store->use_build(p.sweep, options.allow_other_build);
    if (!warning.empty()) fmt::print(stderr, "{}\n", warning);
  }
  p.jobs = job_count(options);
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

/// What the time series adds to the store, so that its cost is seen before it is paid.
void print_timeseries_cost(const SweepSpec& spec) {
  if (!(spec.timeseries_every_s > 0.0)) return;
  const std::int64_t tps = spec.base.run.ticks_per_second;
  const std::int64_t rows =
      timeseries_max_samples(spec.timeseries_every_s, spec.base.run.max_time_s, tps);
  fmt::print(stderr,
             "{}: time series every {:g} s: at most {} rows (about {:.0f} kB) per run in the "
             "timeseries table; [sweep] timeseries_every_s = 0 turns it off\n",
             spec.name,
             static_cast<double>(timeseries_every_ticks(spec.timeseries_every_s, tps)) /
                 static_cast<double>(tps),
             rows, static_cast<double>(rows) * kTimeSeriesRowBytes / 1000.0);
}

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
  if (!options.quiet) print_timeseries_cost(p.spec);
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
  const double every_s = p.spec.timeseries_every_s;
  const RunnerOptions runner{jobs, &StopSignals::requested(), [every_s](const SimConfig& config) {
                               return simulate_with_timeseries(config, every_s);
                             }};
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
  if (options.dry_run) {
    const auto done = prepared_or_reported([&] {
      dry_run(options, stdout);
      return true;
    });
    return done ? 0 : 2;
  }
  auto prepared = prepared_or_reported([&] { return prepare(options); });
  if (!prepared) return 2;
  return execute(*prepared, options);
}

SweepOutcome run_sweep(const SweepOptions& options) {
  if (options.dry_run) {
    dry_run(options, stdout);
    return {0, -1};
  }
  PreparedSweep prepared = prepare(options);
  const int status = execute(prepared, options);
  return {status, prepared.sweep.sweep_id};
}

}  // namespace sf
