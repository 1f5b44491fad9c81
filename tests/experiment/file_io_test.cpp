// Output and input files (experiment/file_io.h), quoting of user input in errors, and the
// axis checks of sweep files that compare by key and by value.
#include "config/file_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/config.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

namespace fs = std::filesystem;

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sf_file_io_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::path dir_;
};

TEST_F(FileIoTest, SameFileByIdentityAndByResolvedPath) {
  write("a.toml", "x");
  fs::create_symlink("a.toml", path("link.toml"));
  fs::create_hard_link(path("a.toml"), path("hard.toml"));
  EXPECT_TRUE(same_file(path("a.toml"), path("link.toml")));
  EXPECT_TRUE(same_file(path("a.toml"), path("hard.toml")));
  EXPECT_TRUE(same_file(path("a.toml"), (dir_ / "." / ".." / dir_.filename() / "a.toml").string()));
  EXPECT_FALSE(same_file(path("a.toml"), path("b.toml")));
  // Not yet existing: a dangling link names the file it would create.
  fs::create_symlink("new.csv", path("dangling.csv"));
  EXPECT_TRUE(same_file(path("dangling.csv"), path("new.csv")));
  EXPECT_TRUE(same_file("-", "/dev/stdout"));
}

TEST_F(FileIoTest, OutputsThatAreInputsStoresOrEachOtherAreRefused) {
  write("exp.toml", "x");
  EXPECT_THROW(check_distinct_paths({{"the experiment file", path("exp.toml")}}, {},
                                    {{"--events", path("exp.toml")}}),
               ConfigError);
  EXPECT_THROW(check_distinct_paths({}, {{"the store", path("s.sqlite")}},
                                    {{"--best-out", path("s.sqlite-wal")}}),
               ConfigError);
  EXPECT_THROW(check_distinct_paths({}, {}, {{"--events", path("o")}, {"--replay", path("o")}}),
               ConfigError);
  EXPECT_NO_THROW(check_distinct_paths({{"the experiment file", path("exp.toml")}}, {},
                                       {{"--events", path("e.csv")}, {"--replay", path("r")}}));
}

TEST_F(FileIoTest, WritesThroughLinksAndKeepsNoTemporaryFile) {
  fs::create_directories(dir_ / "target");
  fs::create_symlink("target/out.csv", path("out.csv"));
  write_output_file(path("out.csv"), "new\n");
  EXPECT_TRUE(fs::is_symlink(path("out.csv")));
  EXPECT_EQ(read(path("target/out.csv")), "new\n");
  write("kept.csv", "old");
  ::chmod(path("kept.csv").c_str(), 0640);
  write_output_file(path("kept.csv"), "replaced");
  EXPECT_EQ(read(path("kept.csv")), "replaced");
  EXPECT_EQ(fs::status(path("kept.csv")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  for (const auto& entry : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST_F(FileIoTest, AnAbandonedOutputLeavesNothing) {
  {
    OutputFile file(path("never.csv"));
    file.stream() << "half";
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FileIoTest, OutputChecksFindUnusablePathsFirst) {
  EXPECT_THROW(check_output_file("--events", ""), ConfigError);
  EXPECT_THROW(check_output_file("--events", path("no/dir/e.csv")), ConfigError);
  EXPECT_THROW(check_output_file("--events", dir_.string()), ConfigError);
  EXPECT_THROW(check_output_file("--best-out", "-"), ConfigError);
  EXPECT_NO_THROW(check_output_file("--events", "-", true));
  EXPECT_NO_THROW(check_output_file("--events", path("e.csv")));
  write("file", "x");
  EXPECT_THROW(check_output_dir("--csv", path("file")), ConfigError);
  EXPECT_NO_THROW(check_output_dir("--csv", path("new/deeper")));
}

TEST_F(FileIoTest, InputFilesMustBeRegularAndSmall) {
  write("small.toml", "[swarm]\n");
  EXPECT_EQ(read_input_file(path("small.toml"), "experiment file"), "[swarm]\n");
  EXPECT_THROW(read_input_file("/dev/zero", "experiment file"), ConfigError);
  EXPECT_THROW(read_input_file(dir_.string(), "experiment file"), ConfigError);
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  EXPECT_THROW(read_input_file(path("fifo"), "sweep file"), ConfigError);
  { std::ofstream(path("huge.toml")).seekp(kMaxInputFileBytes) << 'x'; }
  try {
    read_input_file(path("huge.toml"), "experiment file");
    FAIL() << "a file over the limit was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 1048576 byte (1 MiB) limit"),
              std::string::npos)
        << e.what();
  }
}

TEST(QuoteInput, CutsLongInputAndSpellsOutControlCharacters) {
  EXPECT_EQ(quote_input("a\nb\x01"), "a\\nb\\x01");
  const std::string long_text(5000, 'a');
  EXPECT_EQ(quote_input(long_text).size(), kMaxQuotedChars);
  EXPECT_EQ(quote_input(long_text).substr(kMaxQuotedChars - 3), "...");
  // Never inside a UTF-8 sequence: 2-byte characters cut at a character boundary.
  std::string accents;
  for (int i = 0; i < 300; ++i) accents += "\xc3\xa9";
  const std::string cut = quote_input(accents);
  EXPECT_LE(cut.size(), kMaxQuotedChars);
  EXPECT_EQ((cut.size() - 3) % 2, 0u);
  const ConfigError error("start " + std::string(10000, 'x') + " end");
  EXPECT_LE(std::string(error.what()).size(), kMaxErrorChars);
  EXPECT_NE(std::string(error.what()).find(" end"), std::string::npos);
}

TEST(QuoteInput, SweepNamesWithControlCharactersAreRefused) {
  EXPECT_THROW(parse_sweep_text("[sweep]\nname = \"a\\u001bb\"\nreplicates = 1\n", "s.toml"),
               ConfigError);
  EXPECT_EQ(parse_sweep_text("[sweep]\nreplicates = 1\n", "dir/a\nb.toml").name, "a\\nb");
}

TEST(SweepAxes, OneKeySpelledTwiceIsRefused) {
  EXPECT_THROW(parse_sweep_text("[sweep]\nreplicates = 1\n[sweep.axes]\n\"resources.count\" = "
                                "[4]\nresources.count = [5]\n",
                                "s.toml"),
               ConfigError);
}

TEST(SweepAxes, ValuesAreComparedByValue) {
  for (const char* values : {"[0.0, -0.0]", "[1, 1.0]", "[1e0, 1.0]"})
    EXPECT_THROW(parse_sweep_text(std::string("[sweep]\nreplicates = 1\n[sweep.axes]\n"
                                              "\"arpc.eps_offset_m\" = ") +
                                      values + "\n",
                                  "s.toml"),
                 ConfigError)
        << values;
  // -0.0 alone is 0.0: the same cell, seed and hash as 0.0.
  const SweepSpec negative = parse_sweep_text(
      "[sweep]\nreplicates = 1\n[sweep.axes]\n\"arpc.eps_offset_m\" = [-0.0]\n", "s.toml");
  const SweepSpec positive = parse_sweep_text(
      "[sweep]\nreplicates = 1\n[sweep.axes]\n\"arpc.eps_offset_m\" = [0.0]\n", "s.toml");
  EXPECT_EQ(negative.axes[0].texts, positive.axes[0].texts);
  EXPECT_EQ(sweep_hash(negative), sweep_hash(positive));
}

TEST(SweepAxes, ALongAxisIsCheckedInLinearTime) {
  std::string values;
  for (int i = 1; i <= 100000; ++i) values += (i > 1 ? ", " : "") + std::to_string(i);
  const SweepSpec spec = parse_sweep_text(
      "[sweep]\nreplicates = 1\n[sweep.axes]\n\"run.ticks_per_second\" = [2]\n"
      "\"arpc.candidates\" = [" +
          values + "]\n",
      "s.toml");
  EXPECT_EQ(spec.cell_count(), 100000);
}

}  // namespace
}  // namespace sf
