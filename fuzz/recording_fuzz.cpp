// libFuzzer target: the viewer's recording decoder (RecordingReader: header, events and
// every sample), as `frames` and the replay page read recordings.
#include "core/byte_io.h"
#include "fuzz_support.h"
#include "viewer/recorder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    sf::RecordingReader reader({data, size});
    sf::RecSample state;
    for (std::uint64_t n = 0; reader.next(state); ++n) sf::fuzz::require(n < size);
  } catch (const sf::DecodeError& e) {
    sf::fuzz::require_one_line(e.what());
  }
  return 0;
}
