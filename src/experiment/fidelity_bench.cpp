#include "experiment/fidelity_bench.h"

#include <fmt/format.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "experiment/config.h"
#include "experiment/file_io.h"
#include "experiment/statistics.h"
#include "sim/simulation.h"

namespace sf {

namespace {

std::vector<double> read_reference_times(const std::string& path) {
  std::istringstream in(read_input_file(path, "reference measurements"));
  return parse_reference_times(in, quote_input(path));
}

std::vector<double> simulate_last_pickups(const FidelityBenchOptions& options, double& wall_s) {
  std::vector<double> times(static_cast<size_t>(options.runs), 0.0);
  std::atomic<std::int64_t> next{0};
  const unsigned jobs =
      options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::int64_t i = next++; i < options.runs; i = next++) {
      SimConfig config;  // the paper's Experiment II setup with CPFA
      config.run.seed = options.first_seed + i;
      config.run.end_condition = EndCondition::kLastPickup;  // as CPFA-ARGoS
      config.run.max_time_s = 20000.0;                       // as the reference runs
      const RunResult r = simulate(config);
      times[static_cast<size_t>(i)] = r.last_pickup_s.value_or(config.run.max_time_s);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return times;
}

void print_row(const char* name, const std::vector<double>& v) {
  const Quartiles q = quartiles(v);
  fmt::print("  {:<12} n={:<3} median {:7.1f} s   quartiles {:7.1f} .. {:7.1f} s\n", name, v.size(),
             q.median, q.q1, q.q3);
}

}  // namespace

std::vector<double> parse_reference_times(std::istream& in, const std::string& name) {
  std::vector<double> times;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string seed, time;
    if (!std::getline(row, seed, ',') || !std::getline(row, time, ','))
      throw ConfigError(fmt::format("{}:{}: expected 'seed, time_s, ...'", name, line_number));
    // Strict: the whole field (spaces aside) is a finite number >= 0 (std::stod took "12abc"
    // as 12 and "nan" as NaN, which breaks the rank statistics).
    const auto first = time.find_first_not_of(" \t\r");
    const auto last = time.find_last_not_of(" \t\r");
    const std::string_view text = first == std::string::npos
                                      ? std::string_view()
                                      : std::string_view(time).substr(first, last - first + 1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value) || value < 0.0)
      throw ConfigError(
          fmt::format("{}:{}: time_s '{}' is not a number >= 0", name, line_number, time));
    times.push_back(value);
  }
  if (times.empty()) throw ConfigError(fmt::format("{}: no measurements found", name));
  return times;
}

int run_fidelity_bench(const FidelityBenchOptions& options) {
  const std::vector<double> reference = read_reference_times(options.reference_csv);
  if (options.runs < 2) throw ConfigError("--runs: expected at least 2 runs");
  double wall_s = 0.0;
  const std::vector<double> ours = simulate_last_pickups(options, wall_s);
  fmt::print("CPFA fidelity: last_pickup_s, 14 x 14 m, 16 robots, 48 random resources, 16 tps\n");
  print_row("ARGoS", reference);
  print_row("swarmforage", ours);
  const double ratio = quartiles(ours).median / quartiles(reference).median;
  const MannWhitney test = mann_whitney_u(ours, reference);
  fmt::print("  median ratio {:.3f} ({:+.1f}%), Mann-Whitney U = {:.1f}, p = {:.3f} (two-sided)\n",
             ratio, 100.0 * (ratio - 1.0), test.u, test.p_two_sided);
  fmt::print("  {} runs in {:.2f} s wall ({:.1f} ms per run)\n", options.runs, wall_s,
             1000.0 * wall_s / static_cast<double>(options.runs));
  const bool within = std::abs(ratio - 1.0) <= 0.10 && test.p_two_sided > 0.01;
  fmt::print("  verdict: {}\n", within ? "within +-10% of the reference median and p > 0.01"
                                       : "OUTSIDE the fidelity target (+-10%, p > 0.01)");
  return 0;
}

}  // namespace sf
