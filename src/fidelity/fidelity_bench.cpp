#include "fidelity/fidelity_bench.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "config/config.h"
#include "config/file_io.h"
#include "core/rng.h"
#include "sim/simulation.h"

namespace sf {

namespace {

constexpr double kMaxTime_s = 20000.0;  // MaxSimTimeInSeconds of the ARGoS runs
constexpr double kLogRatioLimit = 0.03;
constexpr double kShareDeviationLimit = 0.10;
constexpr double kMannWhitneyAlpha = 0.05;

/// The configuration the bench runs: defaults, the reference's keys, the user's options, and
/// what the ARGoS runs did (CPFA, end at the last pickup, 20000 s).
SimConfig bench_config(const std::vector<std::string>& reference_sets,
                       const std::vector<std::string>& option_sets) {
  SimConfig config;
  for (const auto& s : reference_sets) apply_override(config, s);
  for (const auto& s : option_sets) apply_override(config, s);
  config.swarm.algorithm = algorithm_index("cpfa");
  config.run.end_condition = EndCondition::kLastPickup;
  config.run.max_time_s = kMaxTime_s;
  validate_config(config, "bench-fidelity");
  return config;
}

std::vector<RunResult> simulate_seeds(const SimConfig& base, const FidelityBenchOptions& options,
                                      double& wall_s) {
  std::vector<RunResult> results(static_cast<size_t>(options.runs));
  std::atomic<std::int64_t> next{0};
  const unsigned jobs =
      options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::int64_t i = next++; i < options.runs; i = next++) {
      SimConfig config = base;
      config.run.seed = options.first_seed + i;
      results[static_cast<size_t>(i)] = simulate(config);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return results;
}

double extra(const RunResult& r, std::string_view name) {
  for (const auto& [key, value] : r.extras)
    if (key == name) return value;
  return std::nan("");
}

/// One figure of each sample, per run; the statistic compared is a function of the runs.
struct PairedSamples {
  std::vector<double> argos;
  std::vector<double> ours;
};

std::uint64_t interval_seed(const std::string& name, int statistic) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return mix_seed(h, static_cast<std::uint64_t>(statistic));
}

std::string interval_text(const Interval& i, const char* format) {
  return fmt::format("[{}, {}]", fmt::format(fmt::runtime(format), i.low),
                     fmt::format(fmt::runtime(format), i.high));
}

/// Mean over runs of each run's share of robot time in `state`.
double mean_share(const std::vector<std::array<double, 4>>& ticks, std::size_t state,
                  const std::vector<std::size_t>* pick = nullptr) {
  double sum = 0.0;
  const std::size_t n = pick ? pick->size() : ticks.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& t = ticks[pick ? (*pick)[k] : k];
    const double total = t[0] + t[1] + t[2] + t[3];
    sum += total > 0.0 ? t[state] / total : 0.0;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double mean_of_picked(const std::vector<double>& values, const std::vector<std::size_t>& pick) {
  double sum = 0.0;
  for (const std::size_t i : pick) sum += values[i];
  return sum / static_cast<double>(pick.size());
}

struct DecileTable {
  std::vector<std::array<double, 10>> argos, ours;
};

double median_of_decile(const std::vector<std::array<double, 10>>& runs, int q,
                        const std::vector<std::size_t>* pick = nullptr) {
  std::vector<double> values;
  const std::size_t n = pick ? pick->size() : runs.size();
  for (std::size_t k = 0; k < n; ++k) values.push_back(runs[pick ? (*pick)[k] : k][q]);
  return median(std::move(values));
}

void print_last_pickup(const ReferenceConfiguration& ref, const std::vector<double>& ours_last,
                       int resamples, FidelityComparison& out) {
  const Quartiles a = quartiles(ref.last_pickups_s), o = quartiles(ours_last);
  const Interval ai =
      bootstrap_median_interval(ref.last_pickups_s, resamples, interval_seed(ref.name, 1));
  const Interval oi = bootstrap_median_interval(ours_last, resamples, interval_seed(ref.name, 2));
  const MannWhitney test = mann_whitney_u(ours_last, ref.last_pickups_s);
  out.mann_whitney_p = test.p_two_sided;
  fmt::print("  last pickup (s)  median          95% CI            quartiles\n");
  fmt::print("    ARGoS  n={:<4} {:8.1f}  {:<18} {:7.1f} .. {:7.1f}\n", ref.last_pickups_s.size(),
             a.median, interval_text(ai, "{:.0f}"), a.q1, a.q3);
  fmt::print("    ours   n={:<4} {:8.1f}  {:<18} {:7.1f} .. {:7.1f}\n", ours_last.size(), o.median,
             interval_text(oi, "{:.0f}"), o.q1, o.q3);
  fmt::print("    gap {:+.1f} %, Mann-Whitney U = {:.1f}, p = {:.3f} (two-sided)\n",
             100.0 * (o.median / a.median - 1.0), test.u, test.p_two_sided);
}

void print_deciles(const ReferenceConfiguration& ref, const DecileTable& d, int resamples,
                   FidelityComparison& out) {
  fmt::print("  pickup deciles (s) ");
  for (int q = 1; q <= 10; ++q) fmt::print("{:>7}", fmt::format("{}%", 10 * q));
  fmt::print("\n");
  std::array<double, 10> a{}, o{};
  std::array<Interval, 10> ai{}, oi{};
  for (int q = 0; q < 10; ++q) {
    a[q] = median_of_decile(d.argos, q);
    o[q] = median_of_decile(d.ours, q);
    const auto decile_interval = [&](const std::vector<std::array<double, 10>>& runs, int id) {
      return bootstrap_interval(
          runs.size(), 1,
          [&](const std::vector<std::size_t>& pick, const std::vector<std::size_t>&) {
            return median_of_decile(runs, q, &pick);
          },
          resamples, interval_seed(ref.name, id));
    };
    ai[q] = decile_interval(d.argos, 100 + q);
    oi[q] = decile_interval(d.ours, 200 + q);
    if (!ai[q].contains(o[q])) out.deciles_outside.push_back(q + 1);
  }
  const auto row = [](const char* label, auto value) {
    fmt::print("    {:<16}", label);
    for (int q = 0; q < 10; ++q) fmt::print("{:>7}", value(q));
    fmt::print("\n");
  };
  row("ARGoS median", [&](int q) { return fmt::format("{:.0f}", a[q]); });
  row("  95% CI low", [&](int q) { return fmt::format("{:.0f}", ai[q].low); });
  row("  95% CI high", [&](int q) { return fmt::format("{:.0f}", ai[q].high); });
  row("ours median", [&](int q) { return fmt::format("{:.0f}", o[q]); });
  row("  95% CI low", [&](int q) { return fmt::format("{:.0f}", oi[q].low); });
  row("  95% CI high", [&](int q) { return fmt::format("{:.0f}", oi[q].high); });
  row("log ratio %", [&](int q) { return fmt::format("{:+.1f}", 100.0 * std::log(o[q] / a[q])); });
  double sum = 0.0;
  for (int q = 0; q < 10; ++q) sum += std::log(o[q] / a[q]);
  out.mean_log_ratio = sum / 10.0;
  out.mean_log_ratio_interval = bootstrap_interval(
      d.ours.size(), d.argos.size(),
      [&](const std::vector<std::size_t>& pick_ours, const std::vector<std::size_t>& pick_argos) {
        double s = 0.0;
        for (int q = 0; q < 10; ++q)
          s += std::log(median_of_decile(d.ours, q, &pick_ours) /
                        median_of_decile(d.argos, q, &pick_argos));
        return s / 10.0;
      },
      resamples, interval_seed(ref.name, 3));
  fmt::print("    mean log ratio over the deciles {:+.1f} % {}\n", 100.0 * out.mean_log_ratio,
             interval_text({100.0 * out.mean_log_ratio_interval.low,
                            100.0 * out.mean_log_ratio_interval.high},
                           "{:+.1f}"));
}

void print_state_shares(const ReferenceConfiguration& ref,
                        const std::vector<std::array<double, 4>>& argos,
                        const std::vector<std::array<double, 4>>& ours, int resamples,
                        FidelityComparison& out) {
  fmt::print(
      "  share of robot time  ARGoS (95% CI)              ours (95% CI)               ratio\n");
  for (std::size_t s = 0; s < kFingerprintStates.size(); ++s) {
    const auto share_interval = [&](const std::vector<std::array<double, 4>>& runs, int id) {
      return bootstrap_interval(
          runs.size(), 1,
          [&](const std::vector<std::size_t>& pick, const std::vector<std::size_t>&) {
            return mean_share(runs, s, &pick);
          },
          resamples, interval_seed(ref.name, id));
    };
    const double a = mean_share(argos, s), o = mean_share(ours, s);
    const Interval ai = share_interval(argos, 300 + static_cast<int>(s));
    const Interval oi = share_interval(ours, 400 + static_cast<int>(s));
    out.worst_share_deviation = std::max(out.worst_share_deviation, std::abs(o / a - 1.0));
    fmt::print("    {:<17} {:.4f} {:<20} {:.4f} {:<20} {:+.1f} %\n", kFingerprintStates[s], a,
               interval_text(ai, "{:.4f}"), o, interval_text(oi, "{:.4f}"), 100.0 * (o / a - 1.0));
  }
}

void print_counters(const ReferenceConfiguration& ref, const std::vector<RunResult>& ours,
                    double ticks_per_second, int resamples) {
  fmt::print("  per run (mean)       ARGoS (95% CI)              ours (95% CI)\n");
  for (std::size_t c = 0; c < kFingerprintCounters.size(); ++c) {
    PairedSamples values;
    for (const auto& run : ref.runs)
      if (run.counters[c]) values.argos.push_back(*run.counters[c]);
    if (values.argos.size() != ref.runs.size()) continue;  // not measured in ARGoS
    const double scale = kFingerprintCounters[c].per_tick ? ticks_per_second : 1.0;
    for (const auto& r : ours)
      values.ours.push_back(scale * extra(r, kFingerprintCounters[c].our_extra));
    const auto mean_interval = [&](const std::vector<double>& v, int id) {
      return bootstrap_interval(
          v.size(), 1,
          [&](const std::vector<std::size_t>& pick, const std::vector<std::size_t>&) {
            return mean_of_picked(v, pick);
          },
          resamples, interval_seed(ref.name, id));
    };
    fmt::print("    {:<17} {:<9.1f} {:<19} {:<9.1f} {:<19}\n", kFingerprintCounters[c].column,
               mean(values.argos),
               interval_text(mean_interval(values.argos, 500 + static_cast<int>(c)), "{:.1f}"),
               mean(values.ours),
               interval_text(mean_interval(values.ours, 600 + static_cast<int>(c)), "{:.1f}"));
  }
}

void print_verdict(const FidelityComparison& c) {
  const auto yes = [](bool ok) { return ok ? "yes" : "NO"; };
  const bool log_ok =
      std::abs(c.mean_log_ratio) <= kLogRatioLimit && c.mean_log_ratio_interval.contains(0.0);
  std::string outside;
  for (const int q : c.deciles_outside)
    outside += fmt::format("{}{}%", outside.empty() ? "" : " ", 10 * q);
  fmt::print(
      "  verdict: mean log ratio within +-3 % with 0 in its CI: {}; every decile inside "
      "ARGoS's CI: {}{}; last pickup p > 0.05: {}; state shares within +-10 %: {}\n",
      yes(log_ok), yes(c.deciles_outside.empty()),
      outside.empty() ? "" : " (outside: " + outside + ")",
      yes(c.mann_whitney_p > kMannWhitneyAlpha),
      yes(c.worst_share_deviation <= kShareDeviationLimit));
}

int run_last_pickup_bench(const FidelityBenchOptions& options) {
  std::istringstream in(read_input_file(options.reference_csv, "reference measurements"));
  ReferenceConfiguration ref;
  ref.name = options.reference_csv;
  ref.last_pickups_s = parse_reference_times(in, quote_input(options.reference_csv));
  double wall_s = 0.0;
  const auto ours = simulate_seeds(bench_config({}, options.sets), options, wall_s);
  std::vector<double> last;
  for (const auto& r : ours) last.push_back(r.last_pickup_s.value_or(kMaxTime_s));
  fmt::print("CPFA fidelity: last_pickup_s, default setup, against {}\n", options.reference_csv);
  FidelityComparison c;
  print_last_pickup(ref, last, options.resamples, c);
  fmt::print("  {} runs in {:.2f} s wall\n", options.runs, wall_s);
  return 0;
}

}  // namespace

std::array<double, 10> pickup_deciles(const std::vector<double>& sorted_pickups_s,
                                      std::int64_t pickups_per_run, double censor_s) {
  std::array<double, 10> deciles{};
  for (int q = 1; q <= 10; ++q) {
    const std::int64_t k = (q * pickups_per_run + 9) / 10;  // ceil(q N / 10)
    const auto index = static_cast<std::size_t>(std::max<std::int64_t>(k, 1) - 1);
    deciles[q - 1] = index < sorted_pickups_s.size() ? sorted_pickups_s[index] : censor_s;
  }
  return deciles;
}

bool FidelityComparison::within() const {
  return std::abs(mean_log_ratio) <= kLogRatioLimit && mean_log_ratio_interval.contains(0.0) &&
         deciles_outside.empty() && mann_whitney_p > kMannWhitneyAlpha &&
         worst_share_deviation <= kShareDeviationLimit;
}

FidelityComparison compare_with_reference(const ReferenceConfiguration& ref,
                                          const std::vector<RunResult>& ours,
                                          std::int64_t resources, double max_time_s,
                                          int resamples) {
  FidelityComparison c;
  c.name = ref.name;
  std::vector<double> ours_last;
  DecileTable deciles;
  std::vector<std::array<double, 4>> argos_ticks, ours_ticks;
  for (const auto& run : ref.runs) {
    deciles.argos.push_back(pickup_deciles(run.pickups_s, resources, max_time_s));
    argos_ticks.push_back(run.state_ticks);
  }
  std::int64_t unfinished = 0;
  for (const auto& r : ours) {
    ours_last.push_back(r.picked_up == resources ? *r.last_pickup_s : max_time_s);
    unfinished += r.picked_up < resources;
    deciles.ours.push_back(pickup_deciles(r.pickup_times_s(), resources, max_time_s));
    std::array<double, 4> t{};
    for (std::size_t s = 0; s < t.size(); ++s)
      t[s] = extra(r, fmt::format("robot_ticks_{}", kFingerprintStates[s]));
    ours_ticks.push_back(t);
  }
  if (unfinished)
    fmt::print(
        "  note: {} of our runs did not pick up every resource within {:.0f} s (counted "
        "at the limit)\n",
        unfinished, max_time_s);
  print_last_pickup(ref, ours_last, resamples, c);
  print_deciles(ref, deciles, resamples, c);
  print_state_shares(ref, argos_ticks, ours_ticks, resamples, c);
  return c;
}

int run_fidelity_bench(const FidelityBenchOptions& options) {
  if (options.runs < 2) throw ConfigError("--runs: expected at least 2 runs");
  if (!options.reference_csv.empty()) return run_last_pickup_bench(options);
  const auto suite = load_reference_suite(options.data_dir);
  for (const auto& name : options.only)
    if (std::none_of(suite.begin(), suite.end(), [&](const auto& c) { return c.name == name; }))
      throw ConfigError(
          fmt::format("--only: no configuration '{}' in {}/manifest.toml", name, options.data_dir));
  fmt::print(
      "CPFA fidelity against the ARGoS runs in {} ({} configurations); ours: {} seeds "
      "from {}{}\n",
      options.data_dir, suite.size(), options.runs, options.first_seed,
      options.sets.empty() ? ""
                           : ", with --set " + fmt::format("{}", fmt::join(options.sets, " ")));
  std::vector<FidelityComparison> comparisons;
  for (const auto& ref : suite) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), ref.name) == options.only.end())
      continue;
    const SimConfig config = bench_config(ref.sets, options.sets);
    double wall_s = 0.0;
    const auto ours = simulate_seeds(config, options, wall_s);
    fmt::print(
        "\n== {}  (ARGoS: {} fingerprinted runs, {} with a last pickup; ours: {} runs, "
        "{:.1f} s wall)\n",
        ref.name, ref.runs.size(), ref.last_pickups_s.size(), ours.size(), wall_s);
    const std::int64_t pickups =
        config.run.stop_after_pickups > 0
            ? std::min(config.run.stop_after_pickups, config.resources.count)
            : config.resources.count;
    FidelityComparison c =
        compare_with_reference(ref, ours, pickups, config.run.max_time_s, options.resamples);
    print_counters(ref, ours, static_cast<double>(config.run.ticks_per_second), options.resamples);
    print_verdict(c);
    comparisons.push_back(std::move(c));
  }
  fmt::print(
      "\nsummary                 mean log ratio (95% CI)      deciles outside  MW p    "
      "worst share  within\n");
  for (const auto& c : comparisons)
    fmt::print("  {:<21} {:+6.1f} % [{:+.1f}, {:+.1f}]       {:<16} {:<7.3f} {:+5.1f} %     {}\n",
               c.name, 100.0 * c.mean_log_ratio, 100.0 * c.mean_log_ratio_interval.low,
               100.0 * c.mean_log_ratio_interval.high, c.deciles_outside.size(), c.mann_whitney_p,
               100.0 * c.worst_share_deviation, c.within() ? "yes" : "NO");
  return 0;
}

}  // namespace sf
