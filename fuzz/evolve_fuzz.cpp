// libFuzzer target: evolve files (parse_evolve_text), then the evolve hash and settings.
#include "evolve/evolve_spec.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::EvolveSpec spec;
  try {
    spec = sf::parse_evolve_text(sf::fuzz::as_text(data, size), "fuzz.toml");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
    return 0;
  }
  sf::fuzz::require(sf::evolve_hash(spec).size() == 16);
  sf::fuzz::require(!sf::evolve_settings_json(spec).empty());
  return 0;
}
