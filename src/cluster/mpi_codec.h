#pragma once
// Compact binary messages between MPI ranks: a run's result (every field the store reads,
// events included) and helpers shared by the sweep and evolve payloads. Varints and raw
// little-endian doubles (exact round trip); a version byte first.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cluster/mpi_env.h"
#include "core/byte_io.h"
#include "sim/run_result.h"

namespace sf {

/// A finished run as a worker sends it: the result (wall_s included) or an error message.
struct EncodedRun {
  RunResult result;
  std::string error;  ///< non-empty: the simulation threw; result is empty
};

std::string encode_run(const RunResult& result, std::string_view error);
/// Throws MpiError on a truncated or foreign message.
EncodedRun decode_run(std::string_view bytes);

/// The writer's bytes as a message.
std::string to_message(const ByteWriter& writer);

void write_strings(ByteWriter& out, const std::vector<std::string>& texts);
std::vector<std::string> read_strings(ByteReader& in);

/// Runs `read(ByteReader&)` over `bytes`, requires every byte to be consumed, and turns
/// decoding failures into MpiError naming `what`.
template <class Fn>
auto read_message(std::string_view bytes, std::string_view what, Fn&& read) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  ByteReader in({data, bytes.size()});
  try {
    auto value = read(in);
    if (!in.at_end()) throw DecodeError("trailing bytes");
    return value;
  } catch (const DecodeError& e) {
    throw MpiError(std::string("MPI: bad ") + std::string(what) + " message: " + e.what());
  }
}

}  // namespace sf
