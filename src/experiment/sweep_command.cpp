#include "experiment/sweep_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include "experiment/bad_input.h"
#include "experiment/mpi_sweep.h"
#include "experiment/progress.h"
#include "experiment/runner.h"
#include "experiment/stop_signals.h"
#include "experiment/store.h"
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

void check_db_target(const std::string& db) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(db, error)) return;
  if (fs::is_directory(db, error))
    throw ConfigError(fmt::format("{}: is a directory; --db needs a store file", db));
  if (fs::file_size(db, error) > 0 && !has_sqlite_header(db))
    throw ConfigError(fmt::format(
        "{}: not an SQLite database; refusing to write into it (choose another --db)", db));
  if (access(db.c_str(), W_OK) != 0)
    throw ConfigError(
        fmt::format("{}: the store is read-only ({}); make it writable or choose another --db", db,
                    std::strerror(errno)));
}

/// The stored sweep with the same hash, a new sweep in an empty store (or with --force-new-sweep);
/// refuses to mix a different sweep into a store that holds one.
StoredSweep select_sweep(ResultStore& store, const SweepSpec& spec, bool force_new) {
  const std::string hash = sweep_hash(spec);
  const auto stored = store.sweeps();
  for (const auto& sweep : stored)
    if (sweep.sweep_hash == hash) return sweep;
  if (!stored.empty() && !force_new) {
    const auto& last = stored.back();
    const std::string others =
        stored.size() > 1 ? fmt::format(" and {} other sweep(s)", stored.size() - 1) : "";
    throw ConfigError(fmt::format(
        "{}: holds sweep '{}' (hash {}){}, not this sweep '{}' (hash {}); use --force-new-sweep "
        "to add it to this store, or another --db file",
        store.path(), last.name, last.sweep_hash, others, spec.name, hash));
  }
  return store.add_sweep(make_sweep_record(spec));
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
  if (options.db.empty()) throw ConfigError("sweep: --db FILE is required");
  PreparedSweep p;
  p.spec = load_sweep_file(options.file, {options.sets, options.replicates});
  validate_sweep_cells(p.spec);
  check_db_target(options.db);
  p.store = std::make_unique<ResultStore>(options.db);
  p.sweep = select_sweep(*p.store, p.spec, options.force_new_sweep);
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

int summarize(const PreparedSweep& p, const Progress& progress, const RunnerStats& stats,
              int jobs) {
  const auto& name = p.spec.name;
  const std::int64_t total = p.spec.run_count();
  if (stats.stopped && StopSignals::signal_number() != 0) {
    fmt::print(stderr,
               "{}: interrupted; {}/{} runs done in {}, {} left: run the same command to "
               "resume\n",
               name, progress.done(), total, p.store->path(), total - progress.done());
    return 128 + StopSignals::signal_number();
  }
  fmt::print(stderr,
             "{}: {}/{} runs done ({} now, {} failed) in {:.1f} s, {:.2f} runs/s on {} "
             "thread(s) -> {}\n",
             name, progress.done() - progress.failed(), total, progress.finished_now(),
             progress.failed(), progress.elapsed_s(), progress.rate_per_s(), jobs, p.store->path());
  if (progress.failed() == 0) return 0;
  fmt::print(stderr,
             "{}: {} run(s) failed (status 'failed', message in extras.error); run the "
             "same command to retry them\n",
             name, progress.failed());
  return 1;
}

int execute(PreparedSweep& p, const SweepOptions& options) {
  const std::int64_t total = p.spec.run_count();
  if (p.pending.empty()) {
    fmt::print(stderr, "{}: all {} runs already done in {}; nothing to run\n", p.spec.name, total,
               p.store->path());
    return 0;
  }
  const int jobs = static_cast<int>(std::min<std::size_t>(p.jobs, p.pending.size()));
  if (!options.quiet)
    fmt::print(stderr,
               "{}: {} runs ({} cells x {} replicates), {} done, running {} on {} "
               "thread(s) -> {}\n",
               p.spec.name, total, p.spec.cell_count(), p.spec.replicates,
               total - static_cast<std::int64_t>(p.pending.size()), p.pending.size(), jobs,
               p.store->path());
  StopSignals signals;
  Progress progress(p.spec.name, total, total - static_cast<std::int64_t>(p.pending.size()),
                    progress_style_for(stderr, options.quiet));
  bool announced_stop = false;
  auto on_finished = [&](FinishedRun&& f) {
    p.store->write_run(p.sweep, f.run, f.result, f.error);
    progress.add_finished(!f.error.empty());
    if (!f.error.empty()) progress.message(describe_failure(p.spec, f));
    progress.refresh();
  };
  auto on_idle = [&] {
    if (StopSignals::requested() && !announced_stop) {
      progress.message(
          fmt::format("{}: stopping: finishing the runs in flight (again to abort "
                      "at once; finished runs are kept)",
                      p.spec.name));
      announced_stop = true;
    }
    progress.refresh();
  };
  const RunnerOptions runner{jobs, &StopSignals::requested(),
                             [](const SimConfig& config) { return simulate(config); }};
  RunnerStats stats;
  try {
    stats = options.run_runs ? options.run_runs(p.spec, p.pending, runner, on_finished, on_idle)
                             : run_sweep_runs(p.spec, p.pending, runner, on_finished, on_idle);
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
