#include "sweep/runner.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

namespace sf {

namespace {

/// Finished runs on their way from the workers to the calling thread.
class ResultQueue {
 public:
  explicit ResultQueue(int workers) : active_(workers) {}

  void push(FinishedRun&& run) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(run));
    }
    ready_.notify_one();
  }
  void worker_done() {
    {
      std::lock_guard lock(mutex_);
      --active_;
    }
    ready_.notify_one();
  }
  /// Moves every queued run to `out`, waiting up to `period` for one. False once every
  /// worker is done and the queue is empty.
  bool wait_pop(std::vector<FinishedRun>& out, std::chrono::milliseconds period) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, period, [&] { return !queue_.empty() || active_ == 0; });
    for (auto& run : queue_) out.push_back(std::move(run));
    queue_.clear();
    return !out.empty() || active_ > 0;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<FinishedRun> queue_;
  int active_;
};

/// Runs handed out by the feed, waiting for a worker.
class RunQueue {
 public:
  void push(const std::vector<std::int64_t>& runs) {
    if (runs.empty()) return;
    {
      std::lock_guard lock(mutex_);
      runs_.insert(runs_.end(), runs.begin(), runs.end());
    }
    ready_.notify_all();
  }
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return runs_.size();
  }
  /// The next run; nullopt once the queue is closed and empty, or `stop()` returns true.
  template <class Stop>
  std::optional<std::int64_t> pop(const Stop& stop) {
    std::unique_lock lock(mutex_);
    for (;;) {
      if (stop()) return std::nullopt;
      if (!runs_.empty()) {
        const std::int64_t run = runs_.front();
        runs_.pop_front();
        return run;
      }
      if (closed_) return std::nullopt;
      // The stop flag is set by a signal handler, which cannot notify: poll it.
      ready_.wait_for(lock, std::chrono::milliseconds(50));
    }
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::int64_t> runs_;
  bool closed_ = false;
};

struct WorkerShared {
  const SweepSpec& spec;
  const RunnerOptions& opts;
  ResultQueue& results;
  RunQueue runs;
  std::atomic<bool> abort{false};

  bool stop_requested() const {
    return abort.load() || (opts.stop != nullptr && opts.stop->load());
  }
};

FinishedRun execute(const WorkerShared& shared, std::int64_t run_index) {
  FinishedRun finished;
  finished.run = sweep_run(shared.spec, run_index);
  const auto start = std::chrono::steady_clock::now();
  try {
    finished.result = shared.opts.simulate(finished.run.config);
  } catch (const std::exception& e) {
    finished.error = *e.what() ? e.what() : "simulation failed";
  } catch (...) {
    finished.error = "simulation failed (unknown exception)";
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  finished.result.wall_s = wall.count();
  return finished;
}

void worker_loop(WorkerShared& shared) {
  while (const auto run = shared.runs.pop([&] { return shared.stop_requested(); }))
    shared.results.push(execute(shared, *run));
  shared.results.worker_done();
}

}  // namespace

RunnerStats run_fed_runs(const SweepSpec& spec, const RunFeed& feed, const RunnerOptions& opts,
                         const std::function<void(FinishedRun&&)>& on_finished,
                         const std::function<void()>& on_idle) {
  RunnerStats stats;
  const auto threads = static_cast<std::size_t>(std::max(opts.jobs, 1));
  bool exhausted = false;
  std::int64_t handed_out = 0;
  const auto stop = [&] { return opts.stop != nullptr && opts.stop->load(); };
  ResultQueue results(static_cast<int>(threads));
  WorkerShared shared{spec, opts, results, {}};
  auto refill = [&] {
    if (exhausted || stop() || shared.abort) return;
    const std::size_t queued = shared.runs.size();
    if (queued >= threads) return;
    const std::vector<std::int64_t> runs = feed(threads - queued, exhausted);
    handed_out += static_cast<std::int64_t>(runs.size());
    shared.runs.push(runs);
    if (exhausted) shared.runs.close();
  };
  refill();
  if (exhausted && handed_out == 0) return stats;

  std::vector<std::thread> workers;
  for (std::size_t t = 0; t < threads; ++t) {
    try {
      workers.emplace_back(worker_loop, std::ref(shared));
    } catch (const std::system_error&) {  // out of threads: run on those already started
      if (workers.empty()) throw;
      for (std::size_t missing = t; missing < threads; ++missing) results.worker_done();
      break;
    }
  }

  std::exception_ptr failure;
  std::vector<FinishedRun> batch;
  while (results.wait_pop(batch, opts.idle_period)) {
    for (auto& run : batch) {
      if (failure) continue;  // discard: the store is unusable
      try {
        on_finished(std::move(run));
        ++stats.finished;
      } catch (...) {
        failure = std::current_exception();
        shared.abort = true;
        shared.runs.close();
      }
    }
    batch.clear();
    if (failure) continue;
    try {
      refill();
    } catch (...) {  // the feed's store failed: finish the runs in flight, then rethrow
      failure = std::current_exception();
      shared.abort = true;
      shared.runs.close();
      continue;
    }
    if (stop()) shared.runs.close();
    if (on_idle) on_idle();
  }
  for (auto& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
  stats.stopped = !exhausted || stats.finished < handed_out;
  return stats;
}

RunnerStats run_sweep_runs(const SweepSpec& spec, const std::vector<std::int64_t>& pending,
                           const RunnerOptions& opts,
                           const std::function<void(FinishedRun&&)>& on_finished,
                           const std::function<void()>& on_idle) {
  if (pending.empty()) return {};
  RunnerOptions capped = opts;
  capped.jobs = static_cast<int>(std::min<std::size_t>(std::max(opts.jobs, 1), pending.size()));
  bool given = false;
  const RunFeed all_at_once = [&](std::size_t, bool& exhausted) {
    exhausted = true;
    if (given) return std::vector<std::int64_t>{};
    given = true;
    return pending;
  };
  return run_fed_runs(spec, all_at_once, capped, on_finished, on_idle);
}

}  // namespace sf
