#pragma once
// A task farm over MPI ranks. Rank 0 (MpiFarm) hands task ids to the worker ranks one at a
// time per worker thread, so long and short tasks balance dynamically, and receives every
// result: it is the only process that writes files. Worker ranks (run_mpi_worker) run the
// tasks on a TaskPool of their own threads.
//
// Liveness: every worker sends a heartbeat at least every heartbeat period; a worker silent
// for longer than the timeout (SWARMFORAGE_MPI_TIMEOUT_S, default 60 s) makes rank 0 throw
// MpiWorkerLost. All waiting is polling (MPI_Iprobe + short sleeps): an idle rank uses no CPU,
// which matters when ranks share cores.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cluster/mpi_env.h"
#include "cluster/mpi_tasks.h"

namespace sf {

/// A worker stopped answering (died, hung or lost its node).
class MpiWorkerLost : public MpiError {
 public:
  using MpiError::MpiError;
};

struct FarmTiming {
  std::chrono::milliseconds timeout{60'000};  ///< silence after which a worker counts as lost
  std::chrono::milliseconds heartbeat{1'000};
};

/// Timeout from SWARMFORAGE_MPI_TIMEOUT_S (seconds, > 0), heartbeat = min(1 s, timeout / 5).
/// Throws MpiError naming the variable if it is not a positive number.
FarmTiming farm_timing_from_env();

/// Rank 0's side. Construction waits for every worker's hello.
class MpiFarm final : public TaskRunner {
 public:
  MpiFarm(const MpiSession& session, FarmTiming timing);
  RoundStats run_round(const std::string& payload, const std::vector<std::int64_t>& tasks,
                       const RoundCallbacks& callbacks) override;
  int slots() const override;
  std::string describe() const override;
  /// Tells every worker to exit and waits for their goodbyes (MPI_Finalize may follow).
  void shutdown();
  /// True if no task has been handed out without its result or round end being settled:
  /// the job can end with shutdown(); otherwise end it with MpiSession::abort.
  bool settled() const { return settled_; }

 private:
  struct Worker {
    int rank = 0;
    int threads = 1;
    std::string host;
    int in_flight = 0;
    bool closed = false;  ///< acknowledged the end of the round / the quit
    std::chrono::steady_clock::time_point last_heard;
  };
  struct Message;
  struct Round;

  bool poll(Message& message);
  void handle_housekeeping(const Message& message);
  void check_alive() const;
  void start_round(const std::string& payload);
  void fill(Worker& worker, Round& round);
  void pump(Round& round, RoundStats& stats);
  void end_round();
  void wait_until_closed(int closing_tag);

  const MpiSession& session_;
  FarmTiming timing_;
  std::vector<Worker> workers_;
  std::int64_t round_ = 0;
  bool settled_ = true;
};

/// A worker rank's whole life: hello, rounds, goodbye. Returns the exit status (0).
int run_mpi_worker(const MpiSession& session, const RoundFactory& factory, int threads,
                   FarmTiming timing);

/// A whole MPI job for a command started by an MPI launcher. Rank 0 runs `rank0(&farm)` and
/// returns its status; the other ranks compute with `factory` on `threads` threads each
/// (0 = default_threads_per_rank). With a single rank it is `rank0(nullptr)`: run locally.
/// A lost worker or an MPI failure inside rank0 is reported (work already stored is kept)
/// with status 1; if tasks were still out, the job ends by MPI_Abort, else by MPI_Finalize.
/// Status 2 if MPI cannot be set up.
int run_mpi_job(int threads, const RoundFactory& factory,
                const std::function<int(TaskRunner*)>& rank0);

}  // namespace sf
