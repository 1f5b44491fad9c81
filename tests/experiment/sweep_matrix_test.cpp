#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "core/hash.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

constexpr const char* kSweep = R"(# three axes
[arena]
size_m = 6

[sweep]
seed = 2025
replicates = 4

[sweep.axes]
"resources.count" = [4, 8]
"swarm.algorithm" = ["cpfa", "gpfa", "arpc"]
"resources.distribution" = ["random", "clustered"]
)";

/// `text` with the first `from` replaced by `to` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

SweepSpec spec_of(const std::string& text, const SweepOverrides& overrides = {}) {
  return parse_sweep_text(text, "matrix.toml", overrides);
}

TEST(SweepMatrix, CellMajorReplicateMinorFirstAxisOutermost) {
  const SweepSpec spec = spec_of(kSweep);
  ASSERT_EQ(spec.run_count(), 2 * 3 * 2 * 4);
  const SweepRun first = sweep_run(spec, 0);
  EXPECT_EQ(first.cell_index, 0);
  EXPECT_EQ(first.replicate, 0);
  const SweepRun fifth = sweep_run(spec, 5);
  EXPECT_EQ(fifth.cell_index, 1);
  EXPECT_EQ(fifth.replicate, 1);
  EXPECT_EQ(describe_cell(spec, 0),
            "resources.count=4, swarm.algorithm=cpfa, resources.distribution=random");
  EXPECT_EQ(describe_cell(spec, 1),
            "resources.count=4, swarm.algorithm=cpfa, resources.distribution=clustered");
  EXPECT_EQ(describe_cell(spec, 2),
            "resources.count=4, swarm.algorithm=gpfa, resources.distribution=random");
  EXPECT_EQ(describe_cell(spec, 6),
            "resources.count=8, swarm.algorithm=cpfa, resources.distribution=random");
  const SweepRun last = sweep_run(spec, spec.run_count() - 1);
  EXPECT_EQ(last.cell_index, 11);
  EXPECT_EQ(last.replicate, 3);
  EXPECT_EQ(last.config.resources.count, 8);
  EXPECT_EQ(last.config.swarm.algorithm, algorithm_index("arpc"));
  EXPECT_EQ(last.config.resources.distribution, Distribution::kClustered);
  EXPECT_DOUBLE_EQ(last.config.arena.size_m, 6.0);  // base value kept
  EXPECT_EQ(last.config.run.seed, run_seed(spec, 11, 3));
}

TEST(SweepMatrix, EveryAlgorithmOfACellAndReplicateSharesTheSeed) {
  const SweepSpec spec = spec_of(kSweep);
  // Key: everything but the algorithm; value: the seeds seen.
  std::map<std::string, std::set<std::int64_t>> seeds_by_layout;
  std::set<std::int64_t> all_seeds;
  for (std::int64_t run = 0; run < spec.run_count(); ++run) {
    const SweepRun r = sweep_run(spec, run);
    EXPECT_GE(r.config.run.seed, 0);
    const std::string layout = std::to_string(r.config.resources.count) + "/" +
                               std::to_string(static_cast<int>(r.config.resources.distribution)) +
                               "/" + std::to_string(r.replicate);
    seeds_by_layout[layout].insert(r.config.run.seed);
    all_seeds.insert(r.config.run.seed);
  }
  ASSERT_EQ(seeds_by_layout.size(), 2u * 2u * 4u);
  for (const auto& [layout, seeds] : seeds_by_layout)
    EXPECT_EQ(seeds.size(), 1u) << layout << " has seeds differing between algorithms";
  // Distinct across replicates, counts and distributions.
  EXPECT_EQ(all_seeds.size(), seeds_by_layout.size());
}

TEST(SweepMatrix, SeedsDependOnSweepSeedAndAreStable) {
  const SweepSpec spec = spec_of(kSweep);
  const SweepSpec other = spec_of(replaced(kSweep, "2025", "2026"));
  EXPECT_NE(run_seed(spec, 0, 0), run_seed(other, 0, 0));
  // Pinned: run seeds are part of the reproducibility contract (stored results must be
  // re-creatable on any machine); a change here needs a deliberate version bump.
  EXPECT_EQ(run_seed(spec, 0, 0), run_seed(spec_of(kSweep), 0, 0));
  EXPECT_EQ(hex64(static_cast<std::uint64_t>(run_seed(spec, 0, 0))), "7bba801ce84ba511");
  EXPECT_EQ(hex64(static_cast<std::uint64_t>(run_seed(spec, 7, 3))), "29a78169eec8902f");
}

TEST(SweepMatrix, HashCoversResolvedSweepButNotComments) {
  const std::string hash = sweep_hash(spec_of(kSweep));
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(sweep_hash(spec_of(std::string("# another comment\n") + kSweep)), hash);
  EXPECT_NE(sweep_hash(spec_of(kSweep, {{"arena.size_m=7"}, {}})), hash);
  EXPECT_NE(sweep_hash(spec_of(kSweep, {{}, 5})), hash);
  EXPECT_NE(sweep_hash(spec_of(
                replaced(kSweep, R"(["cpfa", "gpfa", "arpc"])", R"(["gpfa", "cpfa", "arpc"])"))),
            hash);
  EXPECT_NE(sweep_hash(spec_of(replaced(kSweep, "2025", "9"))), hash);
}

TEST(SweepMatrix, AxesJsonKeepsFileOrderAndTypes) {
  const SweepSpec spec = spec_of(R"([sweep]
replicates = 1
[sweep.axes]
"swarm.algorithm" = ["cpfa", "arpc"]
"arena.size_m" = [8, 10.5]
"resources.count" = [48]
)");
  EXPECT_EQ(axes_json(spec),
            R"({"swarm.algorithm": ["cpfa", "arpc"], "arena.size_m": [8.0, 10.5], )"
            R"("resources.count": [48]})");
}

TEST(SweepMatrix, SweepWithoutAxesIsOneCell) {
  const SweepSpec spec = spec_of("[sweep]\nreplicates = 3\n");
  EXPECT_EQ(spec.cell_count(), 1);
  EXPECT_EQ(spec.run_count(), 3);
  EXPECT_EQ(axes_json(spec), "{}");
  EXPECT_NE(sweep_run(spec, 0).config.run.seed, sweep_run(spec, 1).config.run.seed);
}

}  // namespace
}  // namespace sf
