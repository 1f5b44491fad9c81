#pragma once
// Rounds of independent tasks, run either on local threads or on MPI ranks (mpi_farm.h) with
// the same interface, so sweeps and evolution runs give identical results both ways.
//
// A round is a payload (bytes describing the work: a sweep, a generation's genomes) and a list
// of task ids. A RoundFactory turns the payload into a TaskFn on every process that computes;
// task results are bytes, handed to the caller's thread in completion order.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sf {

/// Computes one task; may throw (the message becomes TaskOutput::error).
using TaskFn = std::function<std::string(std::int64_t task)>;
/// Builds the task function of a round from its payload; throws on a bad payload.
using RoundFactory = std::function<TaskFn(const std::string& payload)>;

struct TaskOutput {
  std::int64_t task = 0;
  std::string bytes;
  std::string error;  ///< non-empty if the task threw
};

/// Worker threads running TaskFn calls; tasks can be added while it runs.
class TaskPool {
 public:
  TaskPool(int threads, TaskFn fn);
  /// Drops queued tasks, waits for the running ones (their results are dropped).
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  void submit(std::int64_t task);
  /// Drops the tasks not yet started; returns how many.
  std::size_t cancel_queued();
  /// Moves finished outputs to `out`, waiting up to `wait` if there are none yet.
  void take(std::vector<TaskOutput>& out, std::chrono::milliseconds wait);
  /// Tasks submitted and not yet taken (queued, running or finished).
  std::size_t outstanding() const;

 private:
  void worker_loop();

  TaskFn fn_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable output_ready_;
  std::deque<std::int64_t> queue_;
  std::vector<TaskOutput> finished_;
  std::size_t outstanding_ = 0;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

struct RoundCallbacks {
  /// Called on the calling thread once per finished task; if it throws, no further task
  /// starts, the tasks in flight are discarded, and the exception leaves run_round.
  std::function<void(TaskOutput&&)> on_output;
  std::function<void()> on_idle;  ///< called at least every idle_period
  std::chrono::milliseconds idle_period{100};
  const std::atomic<bool>* stop = nullptr;  ///< once true, no further task starts
};

struct RoundStats {
  std::int64_t finished = 0;  ///< outputs passed to on_output
  bool stopped = false;       ///< the stop flag left tasks unstarted
};

/// Where rounds run: local threads or MPI worker ranks.
class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  virtual RoundStats run_round(const std::string& payload, const std::vector<std::int64_t>& tasks,
                               const RoundCallbacks& callbacks) = 0;
  /// Threads that compute tasks, over all processes.
  virtual int slots() const = 0;
  /// "2 threads" / "3 ranks (5 threads)".
  virtual std::string describe() const = 0;
};

class ThreadTaskRunner final : public TaskRunner {
 public:
  ThreadTaskRunner(int threads, RoundFactory factory);
  RoundStats run_round(const std::string& payload, const std::vector<std::int64_t>& tasks,
                       const RoundCallbacks& callbacks) override;
  int slots() const override { return threads_; }
  std::string describe() const override;

 private:
  int threads_;
  RoundFactory factory_;
};

}  // namespace sf
