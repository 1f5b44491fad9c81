#pragma once
// Little-endian byte buffers: LEB128 varints, zigzag signed varints, raw doubles and
// length-prefixed strings. Used by the replay recording (viewer/, mirrored by
// replay_decoder.js) and the MPI messages (cluster/).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

/// Bytes that cannot be decoded (truncated, bad magic, unknown version, implausible counts).
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(value); }
  void varint(std::uint64_t value);
  /// Signed integers as zigzag varints: small magnitudes take few bytes.
  void zigzag(std::int64_t value);
  void f64(double value);
  void str(std::string_view text);
  void append(std::span<const std::uint8_t> other);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::uint8_t u8();
  std::uint64_t varint();
  std::int64_t zigzag();
  /// base + a varint delta (ascending ids, ticks); a delta that would run past int64 (a
  /// damaged input) is a DecodeError, not an overflow.
  std::int64_t delta_from(std::int64_t base);
  double f64();
  std::string str();
  /// Reads a varint count and checks it against the bytes left (each item >= 1 byte).
  std::size_t count();

  std::size_t offset() const { return offset_; }
  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  void need(std::size_t n) const;

  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
};

}  // namespace sf
