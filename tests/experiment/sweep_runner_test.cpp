// The parallel runner (real simulator, tiny runs) and the progress reporter.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

#include "sim/simulation.h"
#include "sweep/progress.h"
#include "sweep/runner.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

const SweepSpec& tiny_spec() {
  static const SweepSpec spec = parse_sweep_text(R"([swarm]
robots = 4
[arena]
size_m = 4
[run]
max_time_s = 60
[sweep]
replicates = 5
[sweep.axes]
"resources.count" = [2, 4]
)",
                                                 "runner.toml");
  return spec;
}

std::vector<std::int64_t> all_runs(const SweepSpec& spec) {
  std::vector<std::int64_t> runs(static_cast<std::size_t>(spec.run_count()));
  std::iota(runs.begin(), runs.end(), 0);
  return runs;
}

RunnerOptions options(int jobs, const std::atomic<bool>* stop = nullptr) {
  return {jobs, stop, [](const SimConfig& config) { return simulate(config); }};
}

TEST(SweepRunner, EveryPendingRunOnceWithItsOwnConfig) {
  const SweepSpec& spec = tiny_spec();
  const std::vector<std::int64_t> pending = {9, 0, 4, 5};
  std::vector<std::int64_t> seen;
  const RunnerStats stats = run_sweep_runs(spec, pending, options(3), [&](FinishedRun&& f) {
    EXPECT_TRUE(f.error.empty()) << f.error;
    EXPECT_EQ(f.run.config.run.seed, run_seed(spec, f.run.cell_index, f.run.replicate));
    EXPECT_EQ(f.result.seed, f.run.config.run.seed);
    EXPECT_GT(f.result.wall_s, 0.0);
    seen.push_back(f.run.run_index);
  });
  EXPECT_EQ(stats.finished, 4);
  EXPECT_FALSE(stats.stopped);
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::int64_t>{0, 4, 5, 9}));
}

TEST(SweepRunner, AFeedHandsOutRunsAsThreadsFreeUp) {
  const SweepSpec& spec = tiny_spec();
  std::vector<std::int64_t> left = all_runs(spec), seen;
  std::size_t calls = 0, most = 0;
  const RunFeed feed = [&](std::size_t want, bool& exhausted) {
    ++calls;
    most = std::max(most, want);
    std::vector<std::int64_t> runs;
    // One run per call, and nothing every other call (as when another process holds them).
    if (calls % 2 == 0 && !left.empty()) {
      runs.push_back(left.back());
      left.pop_back();
    }
    exhausted = left.empty();
    return runs;
  };
  RunnerOptions opts = options(2);
  opts.idle_period = std::chrono::milliseconds(5);
  const RunnerStats stats =
      run_fed_runs(spec, feed, opts, [&](FinishedRun&& f) { seen.push_back(f.run.run_index); });
  EXPECT_EQ(stats.finished, spec.run_count());
  EXPECT_FALSE(stats.stopped);
  EXPECT_LE(most, 2u);  // never more than the threads ask for
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, all_runs(spec));
}

TEST(SweepRunner, OneThreadFinishesInQueueOrder) {
  const SweepSpec& spec = tiny_spec();
  std::vector<std::int64_t> seen;
  run_sweep_runs(spec, all_runs(spec), options(1),
                 [&](FinishedRun&& f) { seen.push_back(f.run.run_index); });
  EXPECT_EQ(seen, all_runs(spec));
}

TEST(SweepRunner, StopFlagStartsNoFurtherRuns) {
  const SweepSpec& spec = tiny_spec();
  std::atomic<bool> stop{true};
  std::int64_t calls = 0;
  RunnerStats stats =
      run_sweep_runs(spec, all_runs(spec), options(2, &stop), [&](FinishedRun&&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(stats.stopped);

  // The flag rises while the second run is in flight (as a Ctrl-C would): that run
  // still finishes and is delivered, no third one starts.
  stop = false;
  std::atomic<int> started{0};
  RunnerOptions interrupted = options(1, &stop);
  interrupted.simulate = [&](const SimConfig& config) {
    if (++started == 2) stop = true;
    return simulate(config);
  };
  stats = run_sweep_runs(spec, all_runs(spec), interrupted, [&](FinishedRun&&) { ++calls; });
  EXPECT_EQ(started, 2);
  EXPECT_EQ(stats.finished, 2);
  EXPECT_EQ(calls, 2);
  EXPECT_TRUE(stats.stopped);
}

TEST(SweepRunner, SinkFailureStopsAndPropagates) {
  const SweepSpec& spec = tiny_spec();
  std::int64_t calls = 0;
  EXPECT_THROW(run_sweep_runs(spec, all_runs(spec), options(2),
                              [&](FinishedRun&&) {
                                ++calls;
                                throw std::runtime_error("disk full");
                              }),
               std::runtime_error);
  EXPECT_EQ(calls, 1);  // later results are discarded, not written
}

TEST(SweepRunner, SimulationExceptionsBecomeFailedRuns) {
  const SweepSpec& spec = tiny_spec();
  RunnerOptions throwing = options(2);
  throwing.simulate = [](const SimConfig& config) -> RunResult {
    if (config.resources.count == 4) throw std::invalid_argument("no such thing");
    return simulate(config);
  };
  std::int64_t failed = 0;
  run_sweep_runs(spec, all_runs(spec), throwing, [&](FinishedRun&& f) {
    EXPECT_EQ(f.error.empty(), f.run.config.resources.count == 2);
    if (!f.error.empty()) {
      EXPECT_EQ(f.error, "no such thing");
    }
    failed += !f.error.empty();
  });
  EXPECT_EQ(failed, 5);
}

TEST(SweepProgress, DurationsAndPlainLines) {
  EXPECT_EQ(format_duration(12.4), "12s");
  EXPECT_EQ(format_duration(187), "3m07s");
  EXPECT_EQ(format_duration(7500), "2h05m");
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    Progress progress("demo", 10, 4, ProgressStyle::kLines, out);
    for (int i = 0; i < 6; ++i) {
      progress.add_finished(i == 2);
      progress.refresh();
    }
    EXPECT_EQ(progress.done(), 10);
    EXPECT_EQ(progress.finished_now(), 6);
    EXPECT_EQ(progress.failed(), 1);
  }
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  // One line per 10 % step, none while nothing ran; the last one complete.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6) << text;
  EXPECT_NE(text.find("demo: 10/10 runs (100%), 1 failed"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("runs/s, elapsed "), std::string::npos) << text;
  EXPECT_NE(text.find("demo: 5/10 runs (50%)"), std::string::npos) << text;
}

TEST(SweepProgress, HundredPercentOnlyWhenEveryRunIsStored) {
  EXPECT_EQ(progress_percent(0, 1000), 0);
  EXPECT_EQ(progress_percent(1, 1000), 0);
  EXPECT_EQ(progress_percent(995, 1000), 99);
  EXPECT_EQ(progress_percent(999, 1000), 99);
  EXPECT_EQ(progress_percent(1000, 1000), 100);
  EXPECT_EQ(progress_percent(9'999'999, 10'000'000), 99);
  EXPECT_EQ(progress_percent(0, 0), 100);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    Progress progress("big", 1000, 998, ProgressStyle::kBar, out);
    progress.add_finished(false);
    progress.message("between");  // the bar is drawn on the next refresh, at most every 100 ms
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    progress.refresh();
    progress.add_finished(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    progress.refresh();
  }
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  const std::string full(28, '#');
  const auto at_999 = text.find("999/1000 runs (99%)");
  const auto at_1000 = text.find("1000/1000 runs (100%)");
  ASSERT_NE(at_999, std::string::npos) << text;
  ASSERT_NE(at_1000, std::string::npos) << text;
  EXPECT_LT(at_999, at_1000);
  // The full bar appears only with the last run.
  EXPECT_GT(text.find("[" + full + "]"), at_999) << text;
  EXPECT_NE(text.find("[" + full + "] 1000/1000"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA 0s"), std::string::npos) << text;
}

}  // namespace
}  // namespace sf
