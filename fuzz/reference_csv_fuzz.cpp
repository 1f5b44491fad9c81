// libFuzzer target: the ARGoS reference measurements of bench-fidelity
// (parse_reference_times), then the statistics the bench computes from them.
#include <cmath>
#include <sstream>
#include <string>

#include "config/config.h"
#include "fidelity/fidelity_bench.h"
#include "fidelity/statistics.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(sf::fuzz::as_text(data, size))};
  std::vector<double> times;
  try {
    times = sf::parse_reference_times(in, "fuzz.csv");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
    return 0;
  }
  const sf::Quartiles q = sf::quartiles(times);
  sf::fuzz::require(q.q1 <= q.median && q.median <= q.q3);
  const sf::MannWhitney test = sf::mann_whitney_u(times, {1000.0, 2000.0, 3000.0});
  sf::fuzz::require(test.p_two_sided >= 0.0 && test.p_two_sided <= 1.0);
  return 0;
}
