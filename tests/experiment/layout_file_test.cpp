// The `file` resource layout: the CSV and PNG loaders, path resolution, the content in the
// configuration hash, every validation rule, and runs that use exactly the file's items.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/layout_input.h"
#include "core/sha256.h"
#include "sim/simulation.h"
#include "sim/world_state.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, removed at the end.
class LayoutFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("sf_layout_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  /// A run configuration from an experiment file written into the folder.
  SimConfig load(const std::string& toml) const {
    return load_config_file(write("exp.toml", toml));
  }
  /// The one-line error of loading and validating `toml`, "" if none.
  std::string error_of(const std::string& toml) const {
    try {
      validate_config(load(toml), "exp.toml");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

/// An 8-bit grayscale PNG (no compression: stored deflate blocks), rows top to bottom.
std::string gray_png(const std::vector<std::vector<std::uint8_t>>& rows) {
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  auto crc32 = [](const std::string& data) {
    std::uint32_t crc = 0xffffffffu;
    for (const unsigned char c : data) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
  };
  auto chunk = [&](const std::string& tag, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + tag + data + be32(crc32(tag + data));
  };
  std::string raw;
  for (const auto& row : rows) {
    raw += '\0';
    for (const std::uint8_t v : row) raw += static_cast<char>(v);
  }
  // zlib stream: header, one stored block, Adler-32.
  std::uint32_t a = 1, b = 0;
  for (const unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  const auto n = static_cast<std::uint16_t>(raw.size());
  std::string z = "\x78\x01";
  z += '\x01';
  z += static_cast<char>(n & 0xff), z += static_cast<char>(n >> 8);
  z += static_cast<char>(~n & 0xff), z += static_cast<char>((~n >> 8) & 0xff);
  z += raw + be32((b << 16) | a);
  const std::string header = be32(static_cast<std::uint32_t>(rows[0].size())) +
                             be32(static_cast<std::uint32_t>(rows.size())) +
                             std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", z) +
         chunk("IEND", "");
}

const std::string kFileExp =
    "[resources]\ndistribution = \"file\"\ncount = 3\nfile = \"layout.csv\"\n";

TEST(Sha256, MatchesTheFipsVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_F(LayoutFile, CsvParsesHeadersCommentsBlankLinesAndCrlf) {
  write("layout.csv", "# a comment\r\n\r\nx,y\r\n1.5, -2  # first\r\n\n-3e0,4.25\r\n2,2");
  const SimConfig c = load(kFileExp);
  ASSERT_TRUE(c.resources.file_points);
  const LayoutPoints& p = *c.resources.file_points;
  ASSERT_EQ(p.positions.size(), 3u);
  EXPECT_EQ(p.positions[0].x, 1.5);
  EXPECT_EQ(p.positions[0].y, -2.0);
  EXPECT_EQ(p.positions[1].x, -3.0);
  EXPECT_EQ(p.positions[1].y, 4.25);
  EXPECT_EQ(p.lines, (std::vector<std::int64_t>{4, 6, 7}));
  validate_config(c, "exp.toml");
}

TEST_F(LayoutFile, RelativePathsResolveAgainstTheExperimentFolderAndAreStoredAbsolute) {
  const std::string csv = write("layout.csv", "x_m,y_m\n1,1\n2,2\n3,3\n");
  const SimConfig c = load(kFileExp);
  EXPECT_EQ(c.resources.file, fs::path(csv).lexically_normal().string());
  EXPECT_EQ(config_entry(c, "resources.file")->text, c.resources.file);
  EXPECT_EQ(config_entry(c, "resources.file")->kind, FieldKind::kText);
  // --set: relative to the current directory.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  SimConfig d;
  apply_override(d, "resources.file=layout.csv");
  fs::current_path(cwd);
  EXPECT_EQ(d.resources.file, c.resources.file);
  // "" unsets the file and its digest.
  apply_override(d, "resources.file=");
  EXPECT_EQ(d.resources.file, "");
  EXPECT_EQ(d.resources.file_sha256, "");
  EXPECT_FALSE(d.resources.file_points);
}

TEST_F(LayoutFile, TheFilesContentIsInTheConfigHash) {
  const std::string text = "x_m,y_m\n1,1\n2,2\n3,3\n";
  write("layout.csv", text);
  const SimConfig a = load(kFileExp);
  EXPECT_EQ(a.resources.file_sha256, sha256_hex(text));
  EXPECT_EQ(config_hash(load(kFileExp)), config_hash(a));  // same content, same hash
  write("layout.csv", "x_m,y_m\n1,1\n2,2\n3,3.5\n");
  // A different size re-reads at once; the same size is caught by the modification time.
  const SimConfig b = load(kFileExp);
  EXPECT_NE(b.resources.file_sha256, a.resources.file_sha256);
  EXPECT_NE(config_hash(b), config_hash(a));
  EXPECT_EQ(b.resources.file_points->positions[2].y, 3.5);
}

TEST_F(LayoutFile, PrintedConfigLoadsBackToTheSameHash) {
  write("layout.csv", "x_m,y_m\n1,1\n2,2\n3,3\n");
  const SimConfig a = load(kFileExp);
  const std::string printed = config_to_toml(a);
  EXPECT_NE(printed.find("# file_sha256 = \"" + a.resources.file_sha256 + "\""), std::string::npos);
  EXPECT_EQ(config_hash(parse_config_text(printed, "printed.toml")), config_hash(a));
}

TEST_F(LayoutFile, ARunUsesExactlyTheFilesItemsAtTheirPositions) {
  write("layout.csv", "x_m,y_m\n1,0.5\n-1.2,0.8\n0.4,-1.3\n-0.9,-0.9\n1.4,1.4\n");
  SimConfig c = load(
      "[arena]\nsize_m = 4.0\n[swarm]\nrobots = 6\nplacement = \"nest\"\n[run]\n"
      "max_time_s = 4000.0\n[resources]\ndistribution = \"file\"\ncount = 5\n"
      "file = \"layout.csv\"\n");
  validate_config(c, "exp.toml");
  const std::vector<Vec2> expected = c.resources.file_points->positions;
  EXPECT_EQ(WorldState(c).resource_positions, expected);
  const RunResult r = simulate(c);
  EXPECT_EQ(r.resources, 5);
  std::set<std::int32_t> picked;
  for (const ResourceEvent& e : r.events) {
    if (e.kind != EventKind::kPickup) continue;
    picked.insert(e.resource);
    // The robot picks an item up within reach of the item's file position.
    EXPECT_LT(std::sqrt(distance_sq(e.position, expected[e.resource])), 0.3) << e.resource;
  }
  EXPECT_EQ(picked, (std::set<std::int32_t>{0, 1, 2, 3, 4}));
}

TEST_F(LayoutFile, MaskSamplingFollowsTheDensity) {
  std::vector<std::vector<std::uint8_t>> left(8, std::vector<std::uint8_t>(8, 255));
  for (auto& row : left)
    for (int x = 0; x < 4; ++x) row[x] = 0;
  write("left.png", gray_png(left));
  const std::string exp =
      "[resources]\ndistribution = \"file\"\ncount = 60\ndensity_mask = \"left.png\"\n";
  SimConfig c = load(exp);
  validate_config(c, "exp.toml");
  ASSERT_TRUE(c.resources.mask);
  EXPECT_EQ(c.resources.mask->width, 8);
  const double half = c.arena.forage_half_m() - c.resources.item_radius_m;
  const std::vector<Vec2> items = WorldState(c).resource_positions;
  ASSERT_EQ(items.size(), 60u);
  for (const Vec2 p : items) {
    EXPECT_LT(p.x, 0.0);
    EXPECT_GE(p.x, -half);
    EXPECT_LE(std::abs(p.y), half);
    EXPECT_GE(p.norm(), 0.3);
  }
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(distance_sq(items[i], items[j]), 0.01 - 1e-12);
  // The layout stream decides: the same seed gives the same items, another seed others.
  EXPECT_EQ(WorldState(c).resource_positions, items);
  c.run.seed += 1;
  EXPECT_NE(WorldState(c).resource_positions, items);

  // A darker top half gets about 3x the items of a lighter bottom half (weights 255 vs 85).
  std::vector<std::vector<std::uint8_t>> halves(8, std::vector<std::uint8_t>(8, 0));
  for (int y = 4; y < 8; ++y) halves[y].assign(8, 170);
  write("halves.png", gray_png(halves));
  SimConfig h =
      load("[resources]\ndistribution = \"file\"\ncount = 400\ndensity_mask = \"halves.png\"\n");
  int top = 0;
  for (const Vec2 p : WorldState(h).resource_positions) top += p.y > 0.0;
  EXPECT_NEAR(top / 400.0, 0.75, 0.06);
}

TEST_F(LayoutFile, SweepAxesOverFilesCarryEachFilesPositions) {
  write("a.csv", "x_m,y_m\n1,1\n2,2\n3,3\n");
  write("b.csv", "x_m,y_m\n-1,1\n-2,2\n-3,3\n");
  const std::string sweep =
      write("sweep.toml",
            "[sweep]\nreplicates = 1\n[sweep.axes]\n\"resources.file\" = [\"a.csv\", \"b.csv\"]\n"
            "[resources]\ndistribution = \"file\"\ncount = 3\n");
  const SweepSpec spec = load_sweep_file(sweep, {});
  ASSERT_EQ(spec.axes[0].texts.size(), 2u);
  EXPECT_EQ(spec.axes[0].texts[1], (dir_ / "b.csv").string());
  EXPECT_EQ(cell_config(spec, 0).resources.file_points->positions[0].x, 1.0);
  EXPECT_EQ(cell_config(spec, 1).resources.file_points->positions[0].x, -1.0);
  const std::string hash = sweep_hash(spec);
  write("b.csv", "x_m,y_m\n-1,1\n-2,2\n-3,3.25\n");
  EXPECT_NE(sweep_hash(load_sweep_file(sweep, {})), hash);  // content, not only the path
}

TEST_F(LayoutFile, RunSeedsOfAPathAxisDoNotDependOnWhereTheFilesAre) {
  const std::string text =
      "[sweep]\nreplicates = 2\n[sweep.axes]\n\"resources.file\" = [\"a.csv\", \"b.csv\"]\n"
      "[resources]\ndistribution = \"file\"\ncount = 3\n";
  write("here/a.csv", "x_m,y_m\n1,1\n2,2\n3,3\n");
  write("here/b.csv", "x_m,y_m\n-1,1\n-2,2\n-3,3\n");
  write("there/a.csv", "x_m,y_m\n1,1\n2,2\n3,3\n");
  write("there/b.csv", "x_m,y_m\n-1,1\n-2,2\n-3,3\n");
  const SweepSpec here = load_sweep_file(write("here/sweep.toml", text), {});
  const SweepSpec there = load_sweep_file(write("there/sweep.toml", text), {});
  EXPECT_NE(here.axes[0].texts[0], there.axes[0].texts[0]);  // resolved paths differ
  for (std::int64_t cell = 0; cell < 2; ++cell)
    for (std::int64_t replicate = 0; replicate < 2; ++replicate)
      EXPECT_EQ(run_seed(here, cell, replicate), run_seed(there, cell, replicate));
  EXPECT_NE(run_seed(here, 0, 0), run_seed(here, 1, 0));  // other content, other layout seed
}

TEST_F(LayoutFile, EveryRuleHasAOneLineErrorNamingFileLineAndExpectation) {
  auto exp = [](const std::string& csv, std::int64_t count) {
    return "[resources]\ndistribution = \"file\"\ncount = " + std::to_string(count) +
           "\nfile = \"" + csv + "\"\n";
  };
  auto expect_error = [&](const std::string& toml, const std::string& fragment) {
    const std::string error = error_of(toml);
    EXPECT_NE(error.find(fragment), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  };
  expect_error(exp("missing.csv", 1), "key 'resources.file': ");
  expect_error(exp("missing.csv", 1), "missing.csv");
  write("words.csv", "x_m,y_m\n1,2\n1,two\n");
  expect_error(exp("words.csv", 2), "words.csv:3: expected two numbers x_m,y_m, got \"1,two\"");
  write("three.csv", "x_m,y_m\n1,2,3\n");
  expect_error(exp("three.csv", 1), "three.csv:2: expected 2 columns x_m,y_m, got 3");
  write("nan.csv", "x_m,y_m\nnan,2\n");
  expect_error(exp("nan.csv", 1), "nan.csv:2: expected two finite numbers");
  write("inf.csv", "x_m,y_m\n1,-inf\n");
  expect_error(exp("inf.csv", 1), "inf.csv:2: expected two finite numbers");
  write("header.csv", "x_m;y_m\n");
  expect_error(exp("header.csv", 1), "header.csv:1: expected the header x_m,y_m (or x,y)");
  write("empty.csv", "");
  expect_error(exp("empty.csv", 1), "empty.csv: no positions");
  write("only_header.csv", "x_m,y_m\n# nothing\n");
  expect_error(exp("only_header.csv", 1), "only_header.csv: no positions");
  write("out.csv", "x_m,y_m\n1,1\n0,-6.9\n");
  expect_error(exp("out.csv", 2),
               "out.csv:3: position (0, -6.9) is outside the forage area: expected x and y within "
               "+-6.865 m");
  write("nest.csv", "x_m,y_m\n1,1\n0.1,-0.2\n");
  expect_error(exp("nest.csv", 2), "nest.csv:3: position (0.1, -0.2) is 0.223607 m from the nest");
  write("close.csv", "x_m,y_m\n1,1\n# gap\n2,2\n1.05,1.0\n");
  expect_error(exp("close.csv", 3),
               "close.csv:5: position (1.05, 1) is 0.05 m from line 2's (1, 1): expected items "
               "at least 2 x item radius = 0.1 m apart");
  write("two.csv", "x_m,y_m\n1,1\n2,2\n");
  expect_error(exp("two.csv", 48),
               "resources.count is 48 but " + (dir_ / "two.csv").string() +
                   " has 2 positions; resources.count must equal the file's rows");
  write("fake.png", "x_m,y_m\n1,1\n");
  expect_error("[resources]\ndistribution = \"file\"\ndensity_mask = \"fake.png\"\n",
               "fake.png: not a PNG file");
  write("white.png", gray_png({{255, 255}, {255, 255}}));
  expect_error("[resources]\ndistribution = \"file\"\ndensity_mask = \"white.png\"\n",
               "white.png: every pixel is white or transparent");
  expect_error("[resources]\ndistribution = \"file\"\n", "got neither");
  write("black.png", gray_png({{0, 0}, {0, 0}}));
  expect_error(exp("two.csv", 2) + "density_mask = \"black.png\"\n", "got both");
  expect_error(exp("two.csv", 2) + "file_sha256 = \"00\"\n",
               "key 'resources.file_sha256' is derived");
  expect_error("[resources]\nfile = 3\n", "key 'resources.file': expected a file path");
  // The files are read and checked even when another distribution is used; geometry is not.
  expect_error("[resources]\nfile = \"words.csv\"\n", "words.csv:3:");
  EXPECT_EQ(error_of("[resources]\ncount = 2\nfile = \"out.csv\"\n"), "");
}

}  // namespace
}  // namespace sf
