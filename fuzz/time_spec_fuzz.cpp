// libFuzzer target: `frames --at` time lists (parse_time_list_s) and the frame file names.
#include <cmath>

#include "fuzz_support.h"
#include "viewer/time_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    for (const double t : sf::parse_time_list_s(sf::fuzz::as_text(data, size))) {
      sf::fuzz::require(std::isfinite(t) && t >= 0.0 && t <= 1.0e9);
      sf::fuzz::require(sf::frame_file_stem(t).rfind("frame_", 0) == 0);
    }
  } catch (const sf::TimeSpecError& e) {
    sf::fuzz::require_one_line(e.what());
  }
  return 0;
}
