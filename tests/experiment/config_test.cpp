#include "config/config.h"

#include <gtest/gtest.h>

#include <string>

namespace sf {
namespace {

std::string error_of(const std::string& text) {
  try {
    SimConfig c = parse_config_text(text, "exp.toml");
    validate_config(c, "exp.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsArePaperExperimentTwoWithCpfa) {
  const SimConfig c;
  EXPECT_EQ(c.swarm.algorithm, algorithm_index("cpfa"));
  EXPECT_EQ(c.swarm.robots, 16);
  EXPECT_EQ(c.arena.size_m, 14.0);
  EXPECT_EQ(c.resources.count, 48);
  EXPECT_EQ(c.run.max_time_s, 8000.0);
  EXPECT_EQ(c.run.ticks_per_second, 16);
  EXPECT_EQ(c.params<CpfaParams>().prob_switch_to_search, 0.504);
  EXPECT_EQ(c.params<CpfaParams>().rate_pheromone_decay, 0.03);
}

TEST(Config, ParsesSectionsAndKeys) {
  const SimConfig c = parse_config_text(
      "[swarm]\nalgorithm = \"cpfa\"\nrobots = 6\n[arena]\nsize_m = 10\n"
      "[resources]\ndistribution = \"powerlaw\"\ncount = 256\n",
      "exp.toml");
  EXPECT_EQ(c.swarm.robots, 6);
  EXPECT_EQ(c.arena.size_m, 10.0);  // an integer is accepted for a real
  EXPECT_EQ(c.resources.distribution, Distribution::kPowerlaw);
}

TEST(Config, UnknownKeyNamesFileLineAndSuggestion) {
  const std::string e = error_of("[arena]\nsise_m = 10\n");
  EXPECT_NE(e.find("exp.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("arena.sise_m"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'arena.size_m'"), std::string::npos) << e;
}

TEST(Config, WrongTypeAndRangeAreExplained) {
  std::string e = error_of("[swarm]\nrobots = \"many\"\n");
  EXPECT_NE(e.find("key 'swarm.robots': expected an integer"), std::string::npos) << e;
  e = error_of("[arena]\nsize_m = -3.0\n");
  EXPECT_NE(e.find("expected a real in (0.5, 1000.0] m, got -3.0"), std::string::npos) << e;
  e = error_of("[resources]\ndistribution = \"uniform\"\n");
  EXPECT_NE(e.find("one of \"random\", \"clustered\", \"powerlaw\""), std::string::npos) << e;
  e = error_of("[run]\nticks_per_second = 15\n");
  EXPECT_NE(e.find("even"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorHasLineAndColumn) {
  const std::string e = error_of("[arena\nsize_m = 3\n");
  EXPECT_NE(e.find("exp.toml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(Config, OverridesParseValuesAndNameTheFlag) {
  SimConfig c;
  apply_override(c, "arena.size_m=10");
  apply_override(c, "swarm.algorithm=cpfa");
  apply_override(c, "cpfa.squared_reached_quirk=false");
  EXPECT_EQ(c.arena.size_m, 10.0);
  EXPECT_FALSE(c.params<CpfaParams>().squared_reached_quirk);
  try {
    apply_override(c, "run.seed=abc");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--set run.seed=abc"), std::string::npos);
  }
  EXPECT_THROW(apply_override(c, "noequals"), ConfigError);
  EXPECT_THROW(apply_override(c, "swarm.robotz=3"), ConfigError);
}

TEST(Config, PrintedConfigParsesBackToTheSameHash) {
  SimConfig c;
  apply_override(c, "arena.size_m=12.5");
  apply_override(c, "cpfa.prob_return_to_nest=0.0009318816591985524");
  const SimConfig back = parse_config_text(config_to_toml(c), "printed");
  EXPECT_EQ(config_hash(back), config_hash(c));
  SimConfig other = c;
  other.run.seed = 2;
  EXPECT_NE(config_hash(other), config_hash(c));
}

TEST(Config, AbsurdSizesAreRefusedUpFront) {
  EXPECT_NE(error_of("[swarm]\nrobots = 100000\n[run]\nmax_time_s = 1e7\n").find("robot-ticks"),
            std::string::npos);
}

}  // namespace
}  // namespace sf
