// libFuzzer target: --set assignments (apply_override), one per input line, then
// validate_config on the result.
#include "config/config.h"
#include "fuzz_support.h"

namespace {
constexpr int kMaxAssignments = 16;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest = sf::fuzz::as_text(data, size);
  sf::SimConfig config;
  try {
    for (int n = 0; n < kMaxAssignments && !rest.empty(); ++n) {
      const std::size_t end = rest.find('\n');
      sf::apply_override(config, rest.substr(0, end));
      rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    }
    sf::validate_config(config, "--set");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
  }
  return 0;
}
