#include "experiment/mpi_farm.h"

#include <fmt/format.h>
#include <mpi.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>

#include "experiment/mpi_codec.h"

namespace sf {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollSleep = std::chrono::milliseconds(2);

// Worker -> rank 0.
constexpr int kTagHello = 1;
constexpr int kTagResult = 2;
constexpr int kTagHeartbeat = 3;
constexpr int kTagFatal = 4;
constexpr int kTagRoundClosed = 5;
constexpr int kTagBye = 6;
// Rank 0 -> worker.
constexpr int kTagRound = 10;
constexpr int kTagTask = 11;
constexpr int kTagEndRound = 12;
constexpr int kTagQuit = 13;

void send_bytes(int destination, int tag, std::string_view bytes) {
  check_mpi(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
                     MPI_COMM_WORLD),
            "MPI_Send");
}

/// Receives a pending message from `source` (or any), if there is one.
bool try_receive(int source, int& from, int& tag, std::string& bytes) {
  int flag = 0;
  MPI_Status status;
  check_mpi(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return false;
  int count = 0;
  check_mpi(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  bytes.resize(static_cast<std::size_t>(count));
  check_mpi(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "MPI_Recv");
  from = status.MPI_SOURCE;
  tag = status.MPI_TAG;
  return true;
}

std::string encode_ints(std::int64_t a, std::int64_t b) {
  ByteWriter out;
  out.zigzag(a);
  out.zigzag(b);
  return to_message(out);
}

std::string encode_result(std::int64_t round, const TaskOutput& output) {
  ByteWriter out;
  out.zigzag(round);
  out.zigzag(output.task);
  out.str(output.error);
  out.str(output.bytes);
  return to_message(out);
}

}  // namespace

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

// ---------------------------------------------------------------------------- rank 0

struct MpiFarm::Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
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

/// One message if there is one; otherwise sleeps briefly and checks that workers are alive.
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
  const Worker& worker = workers_[message.from - 1];
  switch (message.tag) {
    case kTagFatal:
      throw MpiError(fmt::format("MPI rank {} ({}): {}", worker.rank, worker.host, message.bytes));
    case kTagRoundClosed:
      workers_[message.from - 1].closed = true;
      return;
    case kTagBye:
      workers_[message.from - 1].closed = true;
      return;
    default:  // heartbeats, stale results of an ended round
      return;
  }
}

void MpiFarm::check_alive() const {
  const auto now = Clock::now();
  for (const auto& worker : workers_) {
    const auto silent = std::chrono::duration<double>(now - worker.last_heard).count();
    if (now - worker.last_heard > timing_.timeout)
      throw MpiWorkerLost(fmt::format(
          "MPI rank {} on {} sent nothing for {:.0f} s (died or hung; timeout "
          "SWARMFORAGE_MPI_TIMEOUT_S={:.0f})",
          worker.rank, worker.host, silent, timing_.timeout.count() / 1000.0));
  }
}

void MpiFarm::send_task(Worker& worker, std::int64_t task) {
  ByteWriter out;
  out.zigzag(task);
  send_bytes(worker.rank, kTagTask, to_message(out));
  ++worker.in_flight;
  settled_ = false;
}

RoundStats MpiFarm::run_round(const std::string& payload, const std::vector<std::int64_t>& tasks,
                              const RoundCallbacks& callbacks) {
  RoundStats stats;
  if (tasks.empty()) return stats;
  ++round_;
  ByteWriter header;
  header.zigzag(round_);
  header.str(payload);
  const std::string round_message = to_message(header);
  for (auto& worker : workers_) {
    send_bytes(worker.rank, kTagRound, round_message);
    worker.in_flight = 0;
    worker.closed = false;
  }
  const auto stop_requested = [&] { return callbacks.stop != nullptr && callbacks.stop->load(); };
  std::size_t next = 0;
  const auto fill = [&](Worker& worker) {
    while (worker.in_flight < worker.threads && next < tasks.size() && !stop_requested())
      send_task(worker, tasks[next++]);
  };
  for (auto& worker : workers_) fill(worker);
  int in_flight = 0;
  for (const auto& worker : workers_) in_flight += worker.in_flight;
  auto last_idle = Clock::now();
  Message message;
  try {
    while (in_flight > 0) {
      if (poll(message)) {
        if (message.tag != kTagResult) {
          handle_housekeeping(message);
          continue;
        }
        auto [round, output] = read_message(message.bytes, "result", [](auto& in) {
          const std::int64_t round = in.zigzag();
          TaskOutput output;
          output.task = in.zigzag();
          output.error = in.str();
          output.bytes = in.str();
          return std::pair(round, std::move(output));
        });
        if (round != round_) continue;
        Worker& worker = workers_[message.from - 1];
        --worker.in_flight;
        --in_flight;
        callbacks.on_output(std::move(output));
        ++stats.finished;
        const int before = worker.in_flight;
        fill(worker);
        in_flight += worker.in_flight - before;
      }
      if (callbacks.on_idle && Clock::now() - last_idle >= callbacks.idle_period) {
        callbacks.on_idle();
        last_idle = Clock::now();
      }
    }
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

// ---------------------------------------------------------------------------- workers

namespace {

class WorkerLoop {
 public:
  WorkerLoop(const RoundFactory& factory, int threads, FarmTiming timing)
      : factory_(factory), threads_(threads), timing_(timing) {}

  int run(const MpiSession& session) {
    ByteWriter hello;
    hello.varint(static_cast<std::uint64_t>(threads_));
    hello.str(session.host());
    send(kTagHello, to_message(hello));
    for (;;) {
      bool busy = false;
      int from = 0, tag = 0;
      while (try_receive(0, from, tag, bytes_)) {
        busy = true;
        if (!handle(tag)) return 0;
      }
      busy |= send_results();
      if (Clock::now() - last_sent_ >= timing_.heartbeat) send(kTagHeartbeat, "");
      if (!busy) std::this_thread::sleep_for(kPollSleep);
    }
  }

 private:
  /// False once rank 0 said quit (the goodbye has been sent).
  bool handle(int tag) {
    switch (tag) {
      case kTagRound:
        start_round();
        return true;
      case kTagTask:
        if (pool_) pool_->submit(read_message(bytes_, "task", [](auto& in) { return in.zigzag(); }));
        return true;
      case kTagEndRound:
        if (pool_) {
          pool_->cancel_queued();
          retired_.push_back(std::move(pool_));  // running tasks finish unseen
        }
        send(kTagRoundClosed, encode_ints(round_, 0));
        return true;
      case kTagQuit:
        send(kTagBye, "");
        return false;
      default:
        throw MpiError(fmt::format("MPI: unexpected message tag {} from rank 0", tag));
    }
  }

  void start_round() {
    auto [round, payload] = read_message(bytes_, "round", [](auto& in) {
      const std::int64_t round = in.zigzag();
      return std::pair(round, in.str());
    });
    round_ = round;
    try {
      pool_ = std::make_unique<TaskPool>(threads_, factory_(payload));
    } catch (const std::exception& e) {
      send(kTagFatal, e.what());
    }
  }

  /// Sends finished results; true if tasks are outstanding (the wait for them was the sleep).
  bool send_results() {
    if (!pool_ || pool_->outstanding() == 0) return false;
    outputs_.clear();
    pool_->take(outputs_, kPollSleep);
    for (const auto& output : outputs_) send(kTagResult, encode_result(round_, output));
    return true;
  }

  void send(int tag, std::string_view bytes) {
    send_bytes(0, tag, bytes);
    last_sent_ = Clock::now();
  }

  const RoundFactory& factory_;
  int threads_;
  FarmTiming timing_;
  std::int64_t round_ = 0;
  std::unique_ptr<TaskPool> pool_;
  std::vector<std::unique_ptr<TaskPool>> retired_;
  std::vector<TaskOutput> outputs_;
  std::string bytes_;
  Clock::time_point last_sent_ = Clock::now();
};

}  // namespace

int run_mpi_worker(const MpiSession& session, const RoundFactory& factory, int threads,
                   FarmTiming timing) {
  WorkerLoop loop(factory, std::max(threads, 1), timing);
  return loop.run(session);
}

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
    return run_mpi_worker(*session, factory, threads > 0 ? threads : default_threads_per_rank(*session),
                          timing);
  std::optional<MpiFarm> farm;
  int status = 0;
  try {
    farm.emplace(*session, timing);
    status = rank0(&*farm);
  } catch (const MpiError& e) {
    fmt::print(stderr,
               "swarmforage: {}\nswarmforage: stopped; everything finished so far is in the store: "
               "run the same command to resume\n",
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
  session->abort(status);
}

}  // namespace sf
