#include "experiment/runner.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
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

struct WorkerShared {
  const SweepSpec& spec;
  const std::vector<std::int64_t>& pending;
  const RunnerOptions& opts;
  ResultQueue& queue;
  std::atomic<std::size_t> next{0};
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
  while (!shared.stop_requested()) {
    const std::size_t i = shared.next.fetch_add(1);
    if (i >= shared.pending.size()) break;
    shared.queue.push(execute(shared, shared.pending[i]));
  }
  shared.queue.worker_done();
}

}  // namespace

RunnerStats run_sweep_runs(const SweepSpec& spec, const std::vector<std::int64_t>& pending,
                           const RunnerOptions& opts,
                           const std::function<void(FinishedRun&&)>& on_finished,
                           const std::function<void()>& on_idle) {
  RunnerStats stats;
  if (pending.empty()) return stats;
  const int threads =
      static_cast<int>(std::min<std::size_t>(std::max(opts.jobs, 1), pending.size()));
  ResultQueue queue(threads);
  WorkerShared shared{spec, pending, opts, queue};
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    try {
      workers.emplace_back(worker_loop, std::ref(shared));
    } catch (const std::system_error&) {  // out of threads: run on those already started
      if (workers.empty()) throw;
      for (int missing = t; missing < threads; ++missing) queue.worker_done();
      break;
    }
  }

  std::exception_ptr failure;
  std::vector<FinishedRun> batch;
  while (queue.wait_pop(batch, opts.idle_period)) {
    for (auto& run : batch) {
      if (failure) continue;  // discard: the store is unusable
      try {
        on_finished(std::move(run));
        ++stats.finished;
      } catch (...) {
        failure = std::current_exception();
        shared.abort = true;
      }
    }
    batch.clear();
    if (on_idle && !failure) on_idle();
  }
  for (auto& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
  stats.stopped = stats.finished < static_cast<std::int64_t>(pending.size());
  return stats;
}

}  // namespace sf
