// A worker rank: says hello, then runs the tasks rank 0 sends on a TaskPool, returning each
// result as it finishes and a heartbeat whenever it has been quiet for a heartbeat period.
#if SF_HAVE_MPI  // else mpi_off.cpp (CMake option SF_MPI)
#include <fmt/format.h>
#include <mpi.h>

#include <memory>

#include "cluster/mpi_codec.h"
#include "cluster/mpi_farm.h"
#include "cluster/mpi_protocol.h"

namespace sf {

namespace mpi_protocol {

void send_bytes(int destination, int tag, std::string_view bytes) {
  check_mpi(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
                     MPI_COMM_WORLD),
            "MPI_Send");
}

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

}  // namespace mpi_protocol

namespace {

using namespace mpi_protocol;

std::string encode_result(std::int64_t round, const TaskOutput& output) {
  ByteWriter out;
  out.zigzag(round);
  out.zigzag(output.task);
  out.str(output.error);
  out.str(output.bytes);
  return to_message(out);
}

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
        if (pool_)
          pool_->submit(read_message(bytes_, "task", [](auto& in) { return in.zigzag(); }));
        return true;
      case kTagEndRound:
        if (pool_) {
          pool_->cancel_queued();
          retired_.push_back(std::move(pool_));  // running tasks finish unseen
        }
        send(kTagRoundClosed, "");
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

}  // namespace sf

#endif  // SF_HAVE_MPI
