// Evolve files: a valid file parses with its genes in order; every kind of mistake is one
// ConfigError naming the file and line (or the key); the hash ignores only name and generations.
#include "evolve/evolve_spec.h"

#include <gtest/gtest.h>

#include <string>

namespace sf {
namespace {

constexpr const char* kValid = R"([swarm]
robots = 4
[arena]
size_m = 4.0
[evolve]
name = "t"
seed = 3
population = 6
generations = 3
trials = 2
selection = "roulette"
fitness = "completion-time"
[[evolve.genes]]
key = "cpfa.prob_return_to_nest"
min = 0.0
max = 0.5
[[evolve.genes]]
key = "arpc.lambda"
min = 5
max = 80
sigma = 4
init = "exponential"
init_rate = 0.1
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// The ConfigError message of parsing `text` as "f.toml" (empty if it parses).
std::string error_of(const std::string& text, const EvolveOverrides& overrides = {}) {
  try {
    parse_evolve_text(text, "f.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(EvolveSpec, ParsesGenesInFileOrderWithDefaults) {
  const EvolveSpec spec = parse_evolve_text(kValid, "dir/f.toml");
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.base.swarm.robots, 4);
  ASSERT_EQ(spec.genes.size(), 2u);
  EXPECT_EQ(spec.genes[0].key, "cpfa.prob_return_to_nest");
  EXPECT_FALSE(spec.genes[0].integer);
  EXPECT_DOUBLE_EQ(spec.genes[0].sigma, 0.05);  // default: a tenth of the range
  EXPECT_EQ(spec.genes[0].origin, "dir/f.toml:13");
  EXPECT_TRUE(spec.genes[1].integer);
  EXPECT_EQ(spec.genes[1].init, GeneInit::kExponential);
  EXPECT_EQ(spec.selection, Selection::kRoulette);
  EXPECT_FALSE(spec.maximise());
  EXPECT_EQ(spec.elites, 1);
}

TEST(EvolveSpec, ErrorsNameFileLineAndKey) {
  const std::string v = kValid;
  const struct {
    std::string text, expected;
  } cases[] = {
      {replaced(v, "trials = 2", "trails = 2"), "f.toml:10: unknown key 'evolve.trails'"},
      {replaced(v, "population = 6", "population = 1"), "f.toml:8: key 'evolve.population'"},
      {replaced(v, "sigma = 4", "sigma = 0"), "f.toml:21: key 'evolve.genes.sigma'"},
      {replaced(v, "max = 0.5", "max = 1.5"), "f.toml:16: gene 'cpfa.prob_return_to_nest' max"},
      {replaced(v, "min = 5", "min = 5.5"), "f.toml:19: gene 'arpc.lambda' min"},
      {replaced(v, "max = 0.5", "max = 0.0"), "f.toml:13: gene 'cpfa.prob_return_to_nest': min"},
      {replaced(v, "\"arpc.lambda\"", "\"arpc.lamda\""), "unknown key 'arpc.lamda'"},
      {replaced(v, "\"arpc.lambda\"", "\"arpc.variant\""), "only real and integer keys"},
      {replaced(v, "\"arpc.lambda\"", "\"run.seed\""), "key 'run.seed'"},
      {replaced(replaced(v, "\"arpc.lambda\"", "\"cpfa.prob_return_to_nest\""), "min = 5\nmax = 80",
                "min = 0.1\nmax = 0.2"),
       "appears twice"},
      {replaced(v, "init_rate = 0.1\n", ""), "needs init_rate"},
      {replaced(v, "selection = \"roulette\"", "selection = \"best\""),
       "f.toml:11: key 'evolve.selection'"},
      {replaced(v, "robots = 4", "robot = 4"), "f.toml:2: unknown key 'swarm.robot'"},
      {replaced(v, "generations = 3", "elites = 6"), "evolve.elites = 6 must be below"},
      {replaced(v, "key = \"arpc.lambda\"\n", ""), "f.toml:17: gene without 'key'"},
      {"[swarm]\nrobots = 4\n", "f.toml: no [evolve] table"},
      {replaced(v, "[evolve]", "[evolv]"), "f.toml:12: unknown key 'evolv.fitness'"},
      {replaced(v, "seed = 3", "seed = 3 ="), "f.toml:7"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in '" << message << "'";
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(EvolveSpec, OverridesAreChecked) {
  EXPECT_NE(error_of(kValid, {{}, 1, {}, {}, {}}).find("--population 1"), std::string::npos);
  EXPECT_NE(error_of(kValid, {{"run.seed=4"}, {}, {}, {}, {}}).find("run.seed"), std::string::npos);
  EXPECT_NE(error_of(kValid, {{"swarm.robotz=4"}, {}, {}, {}, {}}).find("swarm.robotz"),
            std::string::npos);
  const EvolveSpec spec = parse_evolve_text(kValid, "f.toml", {{"swarm.robots=5"}, 8, 9, 3, 4});
  EXPECT_EQ(spec.base.swarm.robots, 5);
  EXPECT_EQ(spec.population, 8);
  EXPECT_EQ(spec.generations, 9);
  EXPECT_EQ(spec.trials, 3);
  EXPECT_EQ(spec.seed, 4);
}

TEST(EvolveSpec, GeneBoundsMustGiveValidConfigurations) {
  // 100000 resources do not fit a 4 m arena: the gene's max is checked with validate_config.
  const std::string text = replaced(replaced(kValid, "max = 80", "max = 100000"), "\"arpc.lambda\"",
                                    "\"resources.count\"");
  EXPECT_NE(error_of(text).find("gene 'resources.count' = 100000"), std::string::npos)
      << error_of(text);
}

TEST(EvolveSpec, HashIgnoresNameAndGenerationsOnly) {
  const std::string base = evolve_hash(parse_evolve_text(kValid, "f.toml"));
  EXPECT_EQ(base, evolve_hash(parse_evolve_text(kValid, "f.toml", {{}, {}, 50, {}, {}})));
  EXPECT_EQ(base, evolve_hash(parse_evolve_text(replaced(kValid, "\"t\"", "\"u\""), "g.toml")));
  for (const auto& changed :
       {replaced(kValid, "seed = 3", "seed = 4"), replaced(kValid, "sigma = 4", "sigma = 5"),
        replaced(kValid, "robots = 4", "robots = 5"), replaced(kValid, "max = 0.5", "max = 0.6"),
        replaced(kValid, "trials = 2", "trials = 3")})
    EXPECT_NE(base, evolve_hash(parse_evolve_text(changed, "f.toml")));
}

}  // namespace
}  // namespace sf
