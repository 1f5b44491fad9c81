// sf::mann_whitney_u (bench-fidelity's test) against scipy's: the cases in
// tests/data/mann_whitney_cases.txt hold scipy.stats.mannwhitneyu's U and p, and the analysis
// package's stats.mann_whitney is checked against the same file (tests/analysis/test_stats.py).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fidelity/statistics.h"

namespace sf {
namespace {

struct Case {
  std::vector<double> a, b;
  double u = 0.0, p = 0.0;
};

std::vector<double> values_after(const std::string& line, const std::string& tag) {
  std::istringstream in(line);
  std::string first;
  in >> first;
  EXPECT_EQ(first, tag) << line;
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

std::vector<Case> read_cases() {
  std::ifstream file(std::string(SF_SOURCE_DIR) + "/tests/data/mann_whitney_cases.txt");
  EXPECT_TRUE(file.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  EXPECT_EQ(lines.size() % 3, 0u);
  std::vector<Case> cases;
  for (std::size_t i = 0; i + 2 < lines.size(); i += 3) {
    Case c{values_after(lines[i], "a"), values_after(lines[i + 1], "b")};
    const std::vector<double> up = values_after(lines[i + 2], "u");
    EXPECT_EQ(up.size(), 2u);
    if (up.size() == 2) c.u = up[0], c.p = up[1];
    cases.push_back(c);
  }
  return cases;
}

TEST(MannWhitneyScipy, SameUAndPAsScipyAsymptotic) {
  const std::vector<Case> cases = read_cases();
  ASSERT_GE(cases.size(), 8u);
  for (const Case& c : cases) {
    const MannWhitney r = mann_whitney_u(c.a, c.b);
    EXPECT_DOUBLE_EQ(r.u, c.u) << c.a.size() << " vs " << c.b.size() << " values";
    EXPECT_NEAR(r.p_two_sided, c.p, 1e-12 + 1e-9 * c.p) << c.a.size() << " vs " << c.b.size();
  }
}

}  // namespace
}  // namespace sf
