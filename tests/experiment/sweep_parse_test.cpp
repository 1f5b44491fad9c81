#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace sf {
namespace {

constexpr const char* kGoodSweep = R"([swarm]
robots = 8

[arena]
size_m = 6

[sweep]
name = "demo"
seed = 77
replicates = 3

[sweep.axes]
"resources.count" = [4, 8]
"swarm.algorithm" = ["cpfa", "gpfa", "arpc"]
"resources.distribution" = ["random", "clustered"]
)";

TEST(SweepParse, ReadsBaseSweepTableAndAxesInFileOrder) {
  const SweepSpec spec = parse_sweep_text(kGoodSweep, "dir/good.toml");
  EXPECT_EQ(spec.name, "demo");
  EXPECT_EQ(spec.seed, 77);
  EXPECT_EQ(spec.replicates, 3);
  EXPECT_EQ(spec.base.swarm.robots, 8);
  EXPECT_DOUBLE_EQ(spec.base.arena.size_m, 6.0);
  ASSERT_EQ(spec.axes.size(), 3u);
  // File order, not the alphabetical order of TOML tables.
  EXPECT_EQ(spec.axes[0].key, "resources.count");
  EXPECT_EQ(spec.axes[1].key, "swarm.algorithm");
  EXPECT_EQ(spec.axes[2].key, "resources.distribution");
  EXPECT_EQ(spec.axes[0].texts, (std::vector<std::string>{"4", "8"}));
  EXPECT_EQ(spec.axes[1].texts, (std::vector<std::string>{"cpfa", "gpfa", "arpc"}));
  EXPECT_EQ(spec.axes[0].kind, FieldKind::kInteger);
  EXPECT_EQ(spec.axes[1].kind, FieldKind::kChoice);
  EXPECT_TRUE(spec.axes[0].enters_seed);
  EXPECT_FALSE(spec.axes[1].enters_seed);
  EXPECT_TRUE(spec.axes[2].enters_seed);
  EXPECT_EQ(spec.cell_count(), 12);
  EXPECT_EQ(spec.run_count(), 36);
  EXPECT_EQ(spec.file_text, kGoodSweep);
}

TEST(SweepParse, TimeSeriesIntervalIsAnOutputSettingOutsideTheHash) {
  const SweepSpec plain = parse_sweep_text(kGoodSweep, "good.toml");
  EXPECT_EQ(plain.timeseries_every_s, kDefaultTimeSeriesEvery_s);
  std::string text(kGoodSweep);
  const std::string off =
      text.replace(text.find("replicates = 3"), 14, "replicates = 3\ntimeseries_every_s = 0");
  const SweepSpec none = parse_sweep_text(off, "good.toml");
  EXPECT_EQ(none.timeseries_every_s, 0.0);
  EXPECT_EQ(sweep_hash(none), sweep_hash(plain));  // resumable with another interval
  std::string every(kGoodSweep);
  every.replace(every.find("replicates = 3"), 14, "replicates = 3\ntimeseries_every_s = 2.5");
  EXPECT_EQ(parse_sweep_text(every, "good.toml").timeseries_every_s, 2.5);
  for (const char* bad : {"-1", "\"10\"", "1e9"}) {
    std::string wrong(kGoodSweep);
    wrong.replace(wrong.find("replicates = 3"), 14,
                  std::string("replicates = 3\ntimeseries_every_s = ") + bad);
    try {
      parse_sweep_text(wrong, "good.toml");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("sweep.timeseries_every_s"), std::string::npos)
          << e.what();
    }
  }
}

TEST(SweepParse, NameDefaultsToFileStemAndUnquotedAxisKeysWork) {
  const SweepSpec spec = parse_sweep_text(R"([sweep]
replicates = 2
[sweep.axes]
arena.size_m = [8, 10.5]
swarm.algorithm = ["cpfa"]
)",
                                          "experiments/exp9.toml");
  EXPECT_EQ(spec.name, "exp9");
  EXPECT_EQ(spec.seed, 1);
  ASSERT_EQ(spec.axes.size(), 2u);
  EXPECT_EQ(spec.axes[0].key, "arena.size_m");
  EXPECT_EQ(spec.axes[0].texts, (std::vector<std::string>{"8.0", "10.5"}));
  EXPECT_EQ(spec.axes[1].key, "swarm.algorithm");
}

TEST(SweepParse, OverridesApplyToBaseAndReplicates) {
  const SweepSpec spec =
      parse_sweep_text(kGoodSweep, "good.toml", {{"swarm.robots=4", "run.max_time_s=50"}, 5});
  EXPECT_EQ(spec.base.swarm.robots, 4);
  EXPECT_DOUBLE_EQ(spec.base.run.max_time_s, 50.0);
  EXPECT_EQ(spec.replicates, 5);
  EXPECT_EQ(spec.run_count(), 60);
  EXPECT_THROW(parse_sweep_text(kGoodSweep, "good.toml", {{"run.seed=3"}, {}}), ConfigError);
  EXPECT_THROW(parse_sweep_text(kGoodSweep, "good.toml", {{"swarm.robot=3"}, {}}), ConfigError);
  EXPECT_THROW(parse_sweep_text(kGoodSweep, "good.toml", {{}, 0}), ConfigError);
}

struct BadSweep {
  const char* label;
  const char* text;
  std::vector<std::string> expected;  ///< substrings of the message
};

std::string sweep_with_axes(const std::string& axes) {
  return "[sweep]\nreplicates = 2\n[sweep.axes]\n" + axes;
}

class SweepParseErrors : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepParseErrors, OneLineMessageNamingFileLineAndKey) {
  const BadSweep& bad = GetParam();
  try {
    parse_sweep_text(bad.text, "bad.toml");
    FAIL() << bad.label << ": no error";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind("bad.toml", 0), 0u) << message;
    for (const auto& part : bad.expected)
      EXPECT_NE(message.find(part), std::string::npos) << bad.label << ": " << message;
  }
}

const std::string kUnknownAxis = sweep_with_axes("\"resources.cont\" = [1, 2]\n");
const std::string kEmptyAxis = sweep_with_axes("\"resources.count\" = []\n");
const std::string kWrongType = sweep_with_axes("\"resources.count\" = [16,\n  \"many\"]\n");
const std::string kBadChoice = sweep_with_axes("\"swarm.algorithm\" = [\"cpfa\", \"aco\"]\n");
const std::string kOutOfRange = sweep_with_axes("\"arena.size_m\" = [10, 0.0]\n");
const std::string kNotAList = sweep_with_axes("\"resources.count\" = 16\n");
const std::string kDuplicate = sweep_with_axes("\"resources.count\" = [16, 32, 16]\n");
const std::string kSeedAxis = sweep_with_axes("\"run.seed\" = [1, 2]\n");
const std::string kNestedList = sweep_with_axes("\"resources.count\" = [[1], [2]]\n");
const std::string kRangeNoTo = sweep_with_axes("\"resources.count\" = { from = 8 }\n");
const std::string kRangeZeroStep =
    sweep_with_axes("\"resources.count\" = { from = 8, to = 16, step = 0 }\n");
const std::string kRangeBackwards = sweep_with_axes("\"resources.count\" = { from = 8, to = 4 }\n");
const std::string kRangeRealStep =
    sweep_with_axes("\"resources.count\" = { from = 8, to = 16, step = 0.5 }\n");
const std::string kRangeUnknownKey =
    sweep_with_axes("\"resources.count\" = { from = 8, stop = 16 }\n");
const std::string kRangeChoice = sweep_with_axes("\"swarm.algorithm\" = { from = 1, to = 2 }\n");
const std::string kRangeTooLong =
    sweep_with_axes("\"resources.count\" = { from = 1, to = 900000000000 }\n");
const std::string kRangeOutOfRange = sweep_with_axes("\"arena.size_m\" = { from = 0, to = 4 }\n");
const std::string kRangeSeed = sweep_with_axes("\"run.seed\" = { from = 1, to = 4 }\n");

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepParseErrors,
    ::testing::Values(
        BadSweep{"unknown base key",
                 "[arena]\nsize = 3\n[sweep]\nreplicates = 1\n",
                 {"bad.toml:2", "arena.size", "did you mean 'arena.size_m'"}},
        BadSweep{"unknown section",
                 "[arenas]\nsize_m = 3\n[sweep]\nreplicates = 1\n",
                 {"bad.toml:2", "arenas.size_m"}},
        BadSweep{"base list",
                 "[arena]\nsize_m = [3, 4]\n[sweep]\nreplicates = 1\n",
                 {"bad.toml:2", "arena.size_m", "sweep.axes"}},
        BadSweep{"base wrong type",
                 "[swarm]\nrobots = 2.5\n[sweep]\nreplicates = 1\n",
                 {"bad.toml:2", "swarm.robots"}},
        BadSweep{"base run.seed",
                 "[run]\nseed = 3\n[sweep]\nreplicates = 1\n",
                 {"bad.toml:2", "run.seed", "[sweep] seed"}},
        BadSweep{"no sweep table", "[arena]\nsize_m = 3\n", {"bad.toml", "[sweep]"}},
        BadSweep{"no replicates", "[sweep]\nseed = 3\n", {"bad.toml", "replicates"}},
        BadSweep{
            "replicates zero", "[sweep]\nreplicates = 0\n", {"bad.toml:2", "sweep.replicates"}},
        BadSweep{"replicates negative",
                 "[sweep]\n\nreplicates = -4\n",
                 {"bad.toml:3", "sweep.replicates"}},
        BadSweep{"replicates text",
                 "[sweep]\nreplicates = \"five\"\n",
                 {"bad.toml:2", "sweep.replicates"}},
        BadSweep{
            "seed negative", "[sweep]\nreplicates = 1\nseed = -1\n", {"bad.toml:3", "sweep.seed"}},
        BadSweep{"unknown sweep key",
                 "[sweep]\nreplicates = 1\nreplicate = 5\n",
                 {"bad.toml:3", "sweep.replicate"}},
        BadSweep{
            "empty name", "[sweep]\nreplicates = 1\nname = \"\"\n", {"bad.toml:3", "sweep.name"}},
        BadSweep{"unknown axis", kUnknownAxis.c_str(), {"bad.toml:4", "resources.cont"}},
        BadSweep{"empty axis", kEmptyAxis.c_str(), {"bad.toml:4", "resources.count", "empty"}},
        BadSweep{"axis wrong type", kWrongType.c_str(), {"bad.toml:5", "resources.count"}},
        BadSweep{"axis bad choice", kBadChoice.c_str(), {"bad.toml:4", "swarm.algorithm", "aco"}},
        BadSweep{"axis out of range", kOutOfRange.c_str(), {"bad.toml:4", "arena.size_m"}},
        BadSweep{"axis not a list", kNotAList.c_str(), {"bad.toml:4", "resources.count", "list"}},
        BadSweep{"axis duplicate", kDuplicate.c_str(), {"bad.toml:4", "twice"}},
        BadSweep{"axis run.seed", kSeedAxis.c_str(), {"bad.toml:4", "run.seed"}},
        BadSweep{"axis nested list", kNestedList.c_str(), {"bad.toml:4", "resources.count"}},
        BadSweep{"range without to", kRangeNoTo.c_str(), {"bad.toml:4", "'from' and 'to'"}},
        BadSweep{"range step zero", kRangeZeroStep.c_str(), {"bad.toml:4", "step > 0"}},
        BadSweep{"range backwards", kRangeBackwards.c_str(), {"bad.toml:4", "to >= from"}},
        BadSweep{"range real step of an integer key",
                 kRangeRealStep.c_str(),
                 {"bad.toml:4", "'step': expected an integer"}},
        BadSweep{"range unknown key", kRangeUnknownKey.c_str(), {"bad.toml:4", "'stop'"}},
        BadSweep{"range of a choice", kRangeChoice.c_str(), {"bad.toml:4", "numeric key"}},
        BadSweep{
            "range too long", kRangeTooLong.c_str(), {"bad.toml:4", "limit of 100000 per axis"}},
        BadSweep{"range value out of range", kRangeOutOfRange.c_str(), {"arena.size_m"}},
        BadSweep{"range run.seed", kRangeSeed.c_str(), {"bad.toml:4", "run.seed"}},
        BadSweep{"syntax error", "[sweep]\nreplicates = = 2\n", {"bad.toml:2", "syntax"}}),
    [](const auto& info) {
      std::string name = info.param.label;
      for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(SweepParse, RangesAreTheListsTheyStandFor) {
  const std::string ranged = sweep_with_axes(
      "\"swarm.robots\" = { from = 8, to = 16, step = 2 }\n"
      "arena = { size_m = { from = 4.1, to = 4.3, step = 0.1 } }\n"
      "\"resources.count\" = { from = 3, to = 4 }\n");
  const std::string listed = sweep_with_axes(
      "\"swarm.robots\" = [8, 10, 12, 14, 16]\n"
      "\"arena.size_m\" = [4.1, 4.2, 4.3]\n"
      "\"resources.count\" = [3, 4]\n");
  const SweepSpec a = parse_sweep_text(ranged, "a.toml");
  const SweepSpec b = parse_sweep_text(listed, "a.toml");
  ASSERT_EQ(a.axes.size(), 3u);
  EXPECT_EQ(a.axes[0].key, "swarm.robots");
  EXPECT_EQ(a.axes[0].texts, (std::vector<std::string>{"8", "10", "12", "14", "16"}));
  EXPECT_EQ(a.axes[1].key, "arena.size_m");
  EXPECT_EQ(a.axes[1].texts, b.axes[1].texts);
  EXPECT_EQ(a.axes[1].texts.size(), 3u);
  EXPECT_EQ(a.axes[2].texts, (std::vector<std::string>{"3", "4"}));
  // The same sweep: same hash, same seeds.
  EXPECT_EQ(sweep_hash(a), sweep_hash(b));
  EXPECT_EQ(run_seed(a, 7, 1), run_seed(b, 7, 1));
  // A range whose step does not reach `to` stops before it.
  const SweepSpec c = parse_sweep_text(
      sweep_with_axes("\"swarm.robots\" = { from = 1, to = 6, step = 2 }\n"), "c.toml");
  EXPECT_EQ(c.axes[0].texts, (std::vector<std::string>{"1", "3", "5"}));
}

TEST(SweepParse, ACellListIsOneAxisOfKeysThatAdvanceTogether) {
  // Robots and arena grow together (3 cells), crossed with two algorithms: 6 cells.
  const std::string text = R"([sweep]
replicates = 2
cells = [
  { "swarm.robots" = 8, "arena.size_m" = 7.0 },
  { swarm = { robots = 16 }, "arena.size_m" = 10.0 },
  { "swarm.robots" = 32, "arena.size_m" = 14.0 },
]
[sweep.axes]
"swarm.algorithm" = ["cpfa", "arpc"]
)";
  const SweepSpec spec = parse_sweep_text(text, "cells.toml");
  ASSERT_EQ(spec.axes.size(), 3u);
  EXPECT_EQ(spec.cell_count(), 6);
  EXPECT_EQ(spec.run_count(), 12);
  const std::string expected[] = {"arena.size_m=7.0, swarm.robots=8, swarm.algorithm=cpfa",
                                  "arena.size_m=7.0, swarm.robots=8, swarm.algorithm=arpc",
                                  "arena.size_m=10.0, swarm.robots=16, swarm.algorithm=cpfa",
                                  "arena.size_m=10.0, swarm.robots=16, swarm.algorithm=arpc",
                                  "arena.size_m=14.0, swarm.robots=32, swarm.algorithm=cpfa",
                                  "arena.size_m=14.0, swarm.robots=32, swarm.algorithm=arpc"};
  for (std::int64_t cell = 0; cell < 6; ++cell)
    EXPECT_EQ(describe_cell(spec, cell), expected[cell]);
  const SimConfig last = cell_config(spec, 5);
  EXPECT_EQ(last.swarm.robots, 32);
  EXPECT_DOUBLE_EQ(last.arena.size_m, 14.0);
  // Algorithms of one listed cell share seeds, as with crossed axes.
  EXPECT_EQ(run_seed(spec, 2, 1), run_seed(spec, 3, 1));
  EXPECT_NE(run_seed(spec, 0, 1), run_seed(spec, 2, 1));
  EXPECT_EQ(axes_json(spec),
            "{\"arena.size_m\": [7.0, 10.0, 14.0], \"swarm.robots\": [8, 16, 32], "
            "\"swarm.algorithm\": [\"cpfa\", \"arpc\"]}");

  // The same values crossed are another sweep (9 x 2 cells), hashed apart.
  const SweepSpec crossed = parse_sweep_text(sweep_with_axes(R"("arena.size_m" = [7.0, 10.0, 14.0]
"swarm.robots" = [8, 16, 32]
"swarm.algorithm" = ["cpfa", "arpc"]
)"),
                                             "crossed.toml");
  EXPECT_EQ(crossed.cell_count(), 18);
  EXPECT_NE(sweep_hash(crossed), sweep_hash(spec));
  // A listed key may repeat values across cells.
  const SweepSpec repeated = parse_sweep_text(R"([sweep]
replicates = 1
cells = [{ "swarm.robots" = 8, "resources.count" = 16 }, { "swarm.robots" = 8, "resources.count" = 32 }]
)",
                                              "r.toml");
  EXPECT_EQ(repeated.cell_count(), 2);
  EXPECT_EQ(axes_json(repeated), "{\"resources.count\": [16, 32], \"swarm.robots\": [8]}");
}

TEST(SweepParse, ACellListIsCheckedCellByCell) {
  const auto message = [](const std::string& cells) {
    try {
      parse_sweep_text("[sweep]\nreplicates = 1\ncells = " + cells + "\n", "bad.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[]").find("bad.toml:3: key 'sweep.cells': expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(message("[1, 2]").find("expected a table of key = value for each cell"),
            std::string::npos);
  EXPECT_NE(message(R"([{ "swarm.robots" = 8 }, { "swarm.robots" = 8, "arena.size_m" = 7 }])")
                .find("this cell sets 2 keys, the first cell 1"),
            std::string::npos);
  EXPECT_NE(message(R"([{ "swarm.robots" = 8 }, { "arena.size_m" = 7 }])")
                .find("key 'arena.size_m' is not set by the first cell"),
            std::string::npos);
  EXPECT_NE(message(R"([{ "swarm.robots" = 8 }, { "swarm.robots" = 8 }])")
                .find("the same cell as at bad.toml:3"),
            std::string::npos);
  EXPECT_NE(message(R"([{ "swarm.robts" = 8 }])").find("unknown key"), std::string::npos);
  EXPECT_NE(message(R"([{ "run.seed" = 8 }])").find("run seeds are derived"), std::string::npos);
  EXPECT_NE(message(R"([{ "swarm.robots" = 0 }])").find("swarm.robots"), std::string::npos);
  try {
    parse_sweep_text(R"([sweep]
replicates = 1
cells = [{ "swarm.robots" = 8 }]
[sweep.axes]
"swarm.robots" = [4, 8]
)",
                     "both.toml");
    FAIL() << "a key in both the cell list and the axes";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is set by both [sweep] cells and [sweep.axes]"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepParse, InvalidCellIsReportedWithItsValues) {
  // Every value alone is in range, but 100000 resources do not fit a 14 m arena.
  const SweepSpec spec = parse_sweep_text(sweep_with_axes(R"("arena.size_m" = [14]
"resources.count" = [16, 100000]
)"),
                                          "cells.toml");
  EXPECT_NO_THROW(validate_sweep_cells(parse_sweep_text(
      sweep_with_axes("\"arena.size_m\" = [14, 12]\n\"resources.count\" = [16, 48]\n"),
      "fine.toml")));
  try {
    validate_sweep_cells(spec);
    FAIL() << "no error for 100000 resources in a 14 m arena";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cells.toml"), std::string::npos) << message;
    EXPECT_NE(message.find("cell 1 (arena.size_m=14.0, resources.count=100000)"), std::string::npos)
        << message;
    EXPECT_NE(message.find("resources.count"), std::string::npos) << message;
  }
}

TEST(SweepParse, LoadFileReportsMissingFile) {
  try {
    load_sweep_file("/nonexistent/dir/sweep.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/sweep.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace sf

namespace sf {
namespace {

std::vector<std::string> axis_texts(const SweepSpec& spec, const std::string& key) {
  for (const auto& axis : spec.axes)
    if (axis.key == key) return axis.texts;
  return {};
}

/// experiments/paper/exp{1,2,3}.toml reproduce Table 1 of the ARPC paper.
TEST(SweepParse, PaperSweepsAreTable1) {
  const std::string dir = SF_SOURCE_DIR "/experiments/paper/";
  const std::vector<std::string> algorithms = {"cpfa", "gpfa", "arpc"};
  const std::vector<std::string> distributions = {"clustered", "powerlaw", "random"};
  std::int64_t total = 0;
  for (const char* name : {"exp1", "exp2", "exp3"}) {
    const SweepSpec spec = load_sweep_file(dir + name + ".toml");
    EXPECT_EQ(spec.name, name);
    EXPECT_EQ(spec.replicates, 50) << name;
    EXPECT_EQ(spec.base.swarm.robots, 16) << name;
    EXPECT_DOUBLE_EQ(spec.base.run.max_time_s, 8000.0) << name;
    EXPECT_EQ(axis_texts(spec, "swarm.algorithm"), algorithms) << name;
    EXPECT_NO_THROW(validate_sweep_cells(spec)) << name;
    total += spec.run_count();
  }
  const SweepSpec exp1 = load_sweep_file(dir + "exp1.toml");
  EXPECT_DOUBLE_EQ(exp1.base.arena.size_m, 14.0);
  EXPECT_EQ(axis_texts(exp1, "resources.count"),
            (std::vector<std::string>{"16", "32", "48", "64", "80"}));
  EXPECT_EQ(axis_texts(exp1, "resources.distribution"), distributions);
  EXPECT_EQ(exp1.run_count(), 5 * 3 * 3 * 50);
  const SweepSpec exp2 = load_sweep_file(dir + "exp2.toml");
  EXPECT_DOUBLE_EQ(exp2.base.arena.size_m, 14.0);
  EXPECT_EQ(exp2.base.resources.count, 48);
  EXPECT_EQ(axis_texts(exp2, "resources.distribution"), distributions);
  EXPECT_EQ(exp2.run_count(), 3 * 3 * 50);
  const SweepSpec exp3 = load_sweep_file(dir + "exp3.toml");
  EXPECT_EQ(exp3.base.resources.count, 48);
  EXPECT_EQ(exp3.base.resources.distribution, Distribution::kRandom);
  EXPECT_EQ(axis_texts(exp3, "arena.size_m"),
            (std::vector<std::string>{"8.0", "10.0", "12.0", "14.0", "16.0"}));
  EXPECT_EQ(exp3.run_count(), 5 * 3 * 50);
  EXPECT_EQ(total, 3450);
}

}  // namespace
}  // namespace sf
