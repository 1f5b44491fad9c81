// libFuzzer target: sweep files (parse_sweep_text), then for small matrices every cell's
// validation, the sweep hash, the axes JSON and the first and last run.
#include "fuzz_support.h"
#include "sweep/sweep.h"

namespace {
constexpr std::int64_t kMaxCellsChecked = 64;  // keeps each input fast
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sf::SweepSpec spec;
  try {
    spec = sf::parse_sweep_text(sf::fuzz::as_text(data, size), "fuzz.toml");
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
    return 0;
  }
  sf::fuzz::require(spec.run_count() >= 1 && spec.run_count() <= sf::kMaxSweepRuns);
  if (spec.cell_count() > kMaxCellsChecked) return 0;
  try {
    sf::validate_sweep_cells(spec);
  } catch (const sf::ConfigError& e) {
    sf::fuzz::require_one_line(e.what());
    return 0;
  }
  sf::fuzz::require(sf::sweep_hash(spec).size() == 16);
  sf::fuzz::require(!sf::axes_json(spec).empty());
  const sf::SweepRun first = sf::sweep_run(spec, 0);
  const sf::SweepRun last = sf::sweep_run(spec, spec.run_count() - 1);
  sf::fuzz::require(first.config.run.seed >= 0 && last.config.run.seed >= 0);
  sf::fuzz::require(last.cell_index == spec.cell_count() - 1);
  return 0;
}
