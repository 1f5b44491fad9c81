#include "core/byte_io.h"

#include <bit>
#include <cstring>
#include <limits>

namespace sf {

void ByteWriter::varint(std::uint64_t value) {
  while (value >= 0x80) {
    bytes_.push_back(static_cast<std::uint8_t>(value | 0x80));
    value >>= 7;
  }
  bytes_.push_back(static_cast<std::uint8_t>(value));
}

void ByteWriter::zigzag(std::int64_t value) {
  const auto bits = static_cast<std::uint64_t>(value);
  varint((bits << 1) ^ (value < 0 ? ~std::uint64_t{0} : std::uint64_t{0}));
}

void ByteWriter::f64(double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}

void ByteWriter::str(std::string_view text) {
  varint(text.size());
  bytes_.insert(bytes_.end(), text.begin(), text.end());
}

void ByteWriter::append(std::span<const std::uint8_t> other) {
  bytes_.insert(bytes_.end(), other.begin(), other.end());
}

void ByteReader::need(std::size_t n) const {
  if (bytes_.size() - offset_ < n) {
    throw DecodeError("truncated at byte " + std::to_string(offset_));
  }
}

std::uint8_t ByteReader::u8() {
  need(1);
  return bytes_[offset_++];
}

std::uint64_t ByteReader::varint() {
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const std::uint8_t byte = u8();
    value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) return value;
  }
  throw DecodeError("bad varint at byte " + std::to_string(offset_));
}

std::int64_t ByteReader::zigzag() {
  const std::uint64_t bits = varint();
  return static_cast<std::int64_t>((bits >> 1) ^ (~(bits & 1) + 1));
}

std::int64_t ByteReader::delta_from(std::int64_t base) {
  const std::uint64_t delta = varint();
  // Unsigned arithmetic: base may be negative (a zigzag id), and the room left above it is
  // then more than INT64_MAX.
  const std::uint64_t room = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) -
                             static_cast<std::uint64_t>(base);
  if (delta > room) throw DecodeError("value out of range");
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(base) + delta);
}

double ByteReader::f64() {
  need(8);
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(bytes_[offset_ + i]) << (8 * i);
  offset_ += 8;
  return std::bit_cast<double>(bits);
}

std::string ByteReader::str() {
  const std::size_t n = count();
  need(n);
  std::string text(reinterpret_cast<const char*>(bytes_.data() + offset_), n);
  offset_ += n;
  return text;
}

std::size_t ByteReader::count() {
  const std::uint64_t n = varint();
  if (n > bytes_.size() - offset_) {
    throw DecodeError("implausible count " + std::to_string(n) + " at byte " +
                      std::to_string(offset_));
  }
  return static_cast<std::size_t>(n);
}

}  // namespace sf
