// libFuzzer target: experiment files (parse_config_text + validate_config). A parsed
// configuration must print (config_to_toml) to a file that parses back to itself.
#include "config/config.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::SimConfig config;
  try {
    config = sf::parse_config_text(sf::fuzz::as_text(data, size), "fuzz.toml");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
    return 0;
  }
  try {
    sf::validate_config(config, "fuzz.toml");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
  }
  const sf::SimConfig printed = sf::parse_config_text(sf::config_to_toml(config), "printed");
  sf::fuzz::require(sf::config_hash(printed) == sf::config_hash(config));
  return 0;
}
