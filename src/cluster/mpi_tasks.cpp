#include "cluster/mpi_tasks.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>

namespace sf {

TaskPool::TaskPool(int threads, TaskFn fn) : fn_(std::move(fn)) {
  for (int t = 0; t < std::max(threads, 1); ++t)
    threads_.emplace_back(&TaskPool::worker_loop, this);
}

TaskPool::~TaskPool() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queue_.clear();
  }
  work_ready_.notify_all();
  for (auto& thread : threads_) thread.join();
}

void TaskPool::submit(std::int64_t task) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(task);
    ++outstanding_;
  }
  work_ready_.notify_one();
}

std::size_t TaskPool::cancel_queued() {
  std::lock_guard lock(mutex_);
  const std::size_t dropped = queue_.size();
  queue_.clear();
  outstanding_ -= dropped;
  return dropped;
}

void TaskPool::take(std::vector<TaskOutput>& out, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  output_ready_.wait_for(lock, wait, [&] { return !finished_.empty(); });
  for (auto& output : finished_) out.push_back(std::move(output));
  outstanding_ -= finished_.size();
  finished_.clear();
}

std::size_t TaskPool::outstanding() const {
  std::lock_guard lock(mutex_);
  return outstanding_;
}

void TaskPool::worker_loop() {
  for (;;) {
    std::int64_t task = 0;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (closing_) return;
      task = queue_.front();
      queue_.pop_front();
    }
    TaskOutput output{task, {}, {}};
    try {
      output.bytes = fn_(task);
    } catch (const std::exception& e) {
      output.error = *e.what() ? e.what() : "task failed";
    } catch (...) {
      output.error = "task failed (unknown exception)";
    }
    {
      std::lock_guard lock(mutex_);
      if (closing_) return;
      finished_.push_back(std::move(output));
    }
    output_ready_.notify_one();
  }
}

ThreadTaskRunner::ThreadTaskRunner(int threads, RoundFactory factory)
    : threads_(std::max(threads, 1)), factory_(std::move(factory)) {}

std::string ThreadTaskRunner::describe() const { return fmt::format("{} thread(s)", threads_); }

RoundStats ThreadTaskRunner::run_round(const std::string& payload,
                                       const std::vector<std::int64_t>& tasks,
                                       const RoundCallbacks& callbacks) {
  RoundStats stats;
  if (tasks.empty()) return stats;
  const auto stop_requested = [&] { return callbacks.stop != nullptr && callbacks.stop->load(); };
  const int threads = static_cast<int>(std::min<std::size_t>(threads_, tasks.size()));
  TaskPool pool(threads, factory_(payload));
  // Keep one task per thread queued, so a stop request leaves the rest unstarted.
  std::size_t next = 0;
  const auto top_up = [&] {
    while (next < tasks.size() && !stop_requested() &&
           pool.outstanding() < static_cast<std::size_t>(2 * threads))
      pool.submit(tasks[next++]);
  };
  top_up();
  std::vector<TaskOutput> batch;
  while (pool.outstanding() > 0) {
    if (stop_requested()) pool.cancel_queued();
    pool.take(batch, callbacks.idle_period);
    for (auto& output : batch) {
      callbacks.on_output(std::move(output));  // a throw destroys the pool: in-flight dropped
      ++stats.finished;
    }
    batch.clear();
    top_up();
    if (callbacks.on_idle) callbacks.on_idle();
  }
  stats.stopped = stats.finished < static_cast<std::int64_t>(tasks.size());
  return stats;
}

}  // namespace sf
