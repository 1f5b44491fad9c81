// Rank 0's side of the task farm, and the whole-job wrapper run_mpi_job. The worker side is
// mpi_worker.cpp; the messages are listed in mpi_protocol.h.
#if SF_HAVE_MPI  // else mpi_off.cpp (CMake option SF_MPI)
#include "cluster/mpi_farm.h"

#include <fmt/format.h>
#include <mpi.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "cluster/mpi_codec.h"
#include "cluster/mpi_protocol.h"

namespace sf {

using namespace mpi_protocol;

FarmTiming farm_timing_from_env() {
  FarmTiming timing;
  const char* text = std::getenv("SWARMFORAGE_MPI_TIMEOUT_S");
  if (text == nullptr) return timing;
  double seconds = 0.0;
  const char* end = text + std::strlen(text);
  auto [ptr, ec] = std::from_chars(text, end, seconds);
  if (ec != std::errc() || ptr != end || !(seconds > 0.0) || seconds > 1.0e6)
    throw MpiError(fmt::format(
        "SWARMFORAGE_MPI_TIMEOUT_S={}: expected a number of seconds in (0, 1e6]", text));
  timing.timeout = std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
  timing.heartbeat = std::min(timing.heartbeat, timing.timeout / 5);
  return timing;
}

struct MpiFarm::Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
};

/// The round in progress: tasks not yet handed out and the caller's callbacks.
struct MpiFarm::Round {
  const std::vector<std::int64_t>& tasks;
  const RoundCallbacks& callbacks;
  std::size_t next = 0;
  int in_flight = 0;

  bool stop_requested() const { return callbacks.stop != nullptr && callbacks.stop->load(); }
};

MpiFarm::MpiFarm(const MpiSession& session, FarmTiming timing)
    : session_(session), timing_(timing) {
  const auto now = Clock::now();
  for (int rank = 1; rank < session.size(); ++rank) workers_.push_back({rank, 0, "", 0, true, now});
  std::size_t greeted = 0;
  Message message;
  while (greeted < workers_.size()) {
    if (!poll(message)) continue;
    if (message.tag != kTagHello) {
      handle_housekeeping(message);
      continue;
    }
    Worker& worker = workers_[message.from - 1];
    std::tie(worker.threads, worker.host) = read_message(message.bytes, "hello", [](auto& in) {
      const int threads = static_cast<int>(in.varint());
      return std::pair(std::max(threads, 1), in.str());
    });
    ++greeted;
  }
}

int MpiFarm::slots() const {
  int total = 0;
  for (const auto& worker : workers_) total += worker.threads;
  return total;
}

std::string MpiFarm::describe() const {
  return fmt::format("{} MPI worker rank(s), {} thread(s)", workers_.size(), slots());
}

/// One message if there is one; otherwise checks that workers are alive and sleeps briefly.
bool MpiFarm::poll(Message& message) {
  if (try_receive(MPI_ANY_SOURCE, message.from, message.tag, message.bytes)) {
    workers_[message.from - 1].last_heard = Clock::now();
    return true;
  }
  check_alive();
  std::this_thread::sleep_for(kPollSleep);
  return false;
}

void MpiFarm::handle_housekeeping(const Message& message) {
  Worker& worker = workers_[message.from - 1];
  switch (message.tag) {
    case kTagFatal:
      throw MpiError(fmt::format("MPI rank {} ({}): {}", worker.rank, worker.host, message.bytes));
    case kTagRoundClosed:
    case kTagBye:
      worker.closed = true;
      return;
    default:  // heartbeats, stale results of an ended round
      return;
  }
}

void MpiFarm::check_alive() const {
  const auto now = Clock::now();
  for (const auto& worker : workers_) {
    if (now - worker.last_heard <= timing_.timeout) continue;
    throw MpiWorkerLost(fmt::format(
        "MPI rank {} on {} sent nothing for {:.0f} s (died or hung; timeout "
        "SWARMFORAGE_MPI_TIMEOUT_S={:.0f})",
        worker.rank, worker.host, std::chrono::duration<double>(now - worker.last_heard).count(),
        timing_.timeout.count() / 1000.0));
  }
}

void MpiFarm::start_round(const std::string& payload) {
  ++round_;
  ByteWriter header;
  header.zigzag(round_);
  header.str(payload);
  const std::string message = to_message(header);
  for (auto& worker : workers_) {
    send_bytes(worker.rank, kTagRound, message);
    worker.in_flight = 0;
    worker.closed = false;
  }
}

/// Hands tasks to the worker until each of its threads has one.
void MpiFarm::fill(Worker& worker, Round& round) {
  while (worker.in_flight < worker.threads && round.next < round.tasks.size() &&
         !round.stop_requested()) {
    ByteWriter out;
    out.zigzag(round.tasks[round.next++]);
    send_bytes(worker.rank, kTagTask, to_message(out));
    ++worker.in_flight;
    ++round.in_flight;
    settled_ = false;
  }
}

/// Receives results until nothing is in flight, refilling the worker that sent each one.
void MpiFarm::pump(Round& round, RoundStats& stats) {
  auto last_idle = Clock::now();
  Message message;
  while (round.in_flight > 0) {
    if (poll(message)) {
      if (message.tag != kTagResult) {
        handle_housekeeping(message);
        continue;
      }
      auto [id, output] = read_message(message.bytes, "result", [](auto& in) {
        const std::int64_t id = in.zigzag();
        TaskOutput output;
        output.task = in.zigzag();
        output.error = in.str();
        output.bytes = in.str();
        return std::pair(id, std::move(output));
      });
      if (id != round_) continue;
      Worker& worker = workers_[message.from - 1];
      --worker.in_flight;
      --round.in_flight;
      round.callbacks.on_output(std::move(output));
      ++stats.finished;
      fill(worker, round);
    }
    if (round.callbacks.on_idle && Clock::now() - last_idle >= round.callbacks.idle_period) {
      round.callbacks.on_idle();
      last_idle = Clock::now();
    }
  }
}

RoundStats MpiFarm::run_round(const std::string& payload, const std::vector<std::int64_t>& tasks,
                              const RoundCallbacks& callbacks) {
  RoundStats stats;
  if (tasks.empty()) return stats;
  Round round{tasks, callbacks};
  start_round(payload);
  for (auto& worker : workers_) fill(worker, round);
  try {
    pump(round, stats);
  } catch (const MpiWorkerLost&) {
    throw;  // the job cannot end cleanly: settled_ stays false
  } catch (...) {
    end_round();  // discard what is in flight, then report
    throw;
  }
  end_round();
  stats.stopped = stats.finished < static_cast<std::int64_t>(tasks.size());
  return stats;
}

void MpiFarm::end_round() {
  for (auto& worker : workers_) {
    worker.closed = false;
    send_bytes(worker.rank, kTagEndRound, "");
  }
  wait_until_closed(kTagRoundClosed);
  for (auto& worker : workers_) worker.in_flight = 0;
  settled_ = true;
}

void MpiFarm::wait_until_closed(int closing_tag) {
  Message message;
  const auto all_closed = [&] {
    for (const auto& worker : workers_)
      if (!worker.closed) return false;
    return true;
  };
  while (!all_closed()) {
    if (!poll(message)) continue;
    if (message.tag == closing_tag || message.tag == kTagFatal) handle_housekeeping(message);
  }
}

void MpiFarm::shutdown() {
  for (auto& worker : workers_) {
    worker.closed = false;
    send_bytes(worker.rank, kTagQuit, "");
  }
  wait_until_closed(kTagBye);
}

namespace {

/// Rank 0: the command on the farm; MPI failures become status 1 with a resume hint.
int run_rank0(MpiSession& session, FarmTiming timing,
              const std::function<int(TaskRunner*)>& rank0) {
  std::optional<MpiFarm> farm;
  int status = 0;
  try {
    farm.emplace(session, timing);
    status = rank0(&*farm);
  } catch (const MpiError& e) {
    fmt::print(stderr,
               "swarmforage: {}\nswarmforage: stopped; everything finished so far is in the "
               "store: run the same command to resume\n",
               e.what());
    status = 1;
  }
  if (farm && farm->settled()) {
    try {
      farm->shutdown();
      return status;
    } catch (const MpiError& e) {
      fmt::print(stderr, "swarmforage: {}\n", e.what());
      status = std::max(status, 1);
    }
  }
  session.abort(status);  // tasks are out on ranks that may never answer
}

}  // namespace

int run_mpi_job(int threads, const RoundFactory& factory,
                const std::function<int(TaskRunner*)>& rank0) {
  std::optional<MpiSession> session;
  FarmTiming timing;
  try {
    timing = farm_timing_from_env();
    session.emplace(detect_mpi_launch());
  } catch (const MpiError& e) {
    fmt::print(stderr, "swarmforage: {}\n", e.what());
    return 2;
  }
  if (session->size() == 1) return rank0(nullptr);
  if (session->rank() != 0)
    return run_mpi_worker(*session, factory,
                          threads > 0 ? threads : default_threads_per_rank(*session), timing);
  return run_rank0(*session, timing, rank0);
}

}  // namespace sf

#endif  // SF_HAVE_MPI
