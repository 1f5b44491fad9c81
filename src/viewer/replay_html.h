#pragma once
// The replay page: one self-contained HTML file (inline CSS and JS, the recording embedded
// as base64, no network access) that plays a recording on a canvas.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace sf {

std::string base64_encode(std::span<const std::uint8_t> bytes);

/// The page for `recording` (bytes from Recorder::bytes()); `title` is shown in the header.
std::string build_replay_html(std::span<const std::uint8_t> recording, std::string_view title);

/// Writes build_replay_html() to `path`; throws std::runtime_error if the file cannot be written.
void write_replay_html(const std::string& path, std::span<const std::uint8_t> recording,
                       std::string_view title);

}  // namespace sf
