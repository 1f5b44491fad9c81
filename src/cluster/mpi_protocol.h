#pragma once
// The messages between rank 0 (MpiFarm) and the worker ranks (run_mpi_worker): tags and the
// point-to-point helpers both sides use. Internal to mpi_farm.cpp and mpi_worker.cpp.
//
//   worker -> 0: hello(threads, host), result(round, task, error, bytes), heartbeat,
//                fatal(text), round-closed(round), bye
//   0 -> worker: round(id, payload), task(id), end-round, quit
#include <chrono>
#include <string>
#include <string_view>

namespace sf::mpi_protocol {

using Clock = std::chrono::steady_clock;
/// Sleep between polls of an idle rank.
inline constexpr auto kPollSleep = std::chrono::milliseconds(2);

inline constexpr int kTagHello = 1;
inline constexpr int kTagResult = 2;
inline constexpr int kTagHeartbeat = 3;
inline constexpr int kTagFatal = 4;
inline constexpr int kTagRoundClosed = 5;
inline constexpr int kTagBye = 6;
inline constexpr int kTagRound = 10;
inline constexpr int kTagTask = 11;
inline constexpr int kTagEndRound = 12;
inline constexpr int kTagQuit = 13;

/// MPI_Send of raw bytes on MPI_COMM_WORLD; throws MpiError.
void send_bytes(int destination, int tag, std::string_view bytes);
/// Receives a pending message from `source` (or MPI_ANY_SOURCE) if there is one.
bool try_receive(int source, int& from, int& tag, std::string& bytes);

}  // namespace sf::mpi_protocol
