#pragma once
// Shared checks of the libFuzzer targets: an expected error must be one line (the bad-input
// policy, docs/robustness.md); anything else that escapes a target is a finding.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace sf::fuzz {

/// The fuzz input as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts (a libFuzzer finding) unless `message` is one non-empty line.
inline void require_one_line(const char* message) {
  if (message[0] == '\0' || std::strchr(message, '\n') != nullptr) std::abort();
}

/// Aborts unless `condition` holds.
inline void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace sf::fuzz
