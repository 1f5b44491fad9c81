// GA operators: bounds are respected (clamp, reflect, integers), initial distributions follow
// the spec, elites survive unchanged, selection favours better genomes, and everything is a
// function of the random stream.
#include "evolve/evolve_ga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

EvolveSpec two_gene_spec() {
  EvolveSpec spec;
  spec.population = 40;
  spec.genes = {{"cpfa.prob_switch_to_search", false, 0.0, 1.0, 0.3, GeneInit::kUniform, 1.0, ""},
                {"arpc.lambda", true, 2.0, 9.0, 2.0, GeneInit::kUniform, 1.0, ""}};
  spec.mutation_rate = 0.5;
  spec.crossover_rate = 0.7;
  return spec;
}

TEST(EvolveGa, BoundGeneClampsReflectsAndRounds) {
  const Gene real{"k", false, 0.0, 1.0, 0.1, GeneInit::kUniform, 1.0, ""};
  EXPECT_DOUBLE_EQ(bound_gene(real, BoundMode::kClamp, 1.3), 1.0);
  EXPECT_DOUBLE_EQ(bound_gene(real, BoundMode::kClamp, -0.2), 0.0);
  EXPECT_NEAR(bound_gene(real, BoundMode::kReflect, 1.3), 0.7, 1e-12);
  EXPECT_NEAR(bound_gene(real, BoundMode::kReflect, -0.2), 0.2, 1e-12);
  EXPECT_NEAR(bound_gene(real, BoundMode::kReflect, 2.25), 0.25, 1e-12);  // two folds
  EXPECT_DOUBLE_EQ(bound_gene(real, BoundMode::kReflect, 0.4), 0.4);
  const Gene integer{"k", true, 2.0, 9.0, 1.0, GeneInit::kUniform, 1.0, ""};
  EXPECT_DOUBLE_EQ(bound_gene(integer, BoundMode::kClamp, 4.6), 5.0);
  EXPECT_DOUBLE_EQ(bound_gene(integer, BoundMode::kReflect, 10.0), 8.0);
}

TEST(EvolveGa, InitialPopulationFollowsTheDistributions) {
  EvolveSpec spec = two_gene_spec();
  spec.population = 4000;
  spec.genes[0].init = GeneInit::kExponential;
  spec.genes[0].init_rate = 5.0;  // mean 0.2 inside [0, 1]
  Rng rng(12, StreamPurpose::kEvolve);
  const auto population = initial_population(spec, rng);
  ASSERT_EQ(population.size(), 4000u);
  double mean = 0.0;
  std::array<int, 10> counts{};
  for (const auto& genome : population) {
    ASSERT_EQ(genome.size(), 2u);
    EXPECT_GE(genome[0], 0.0);
    EXPECT_LE(genome[0], 1.0);
    mean += genome[0];
    EXPECT_EQ(genome[1], std::round(genome[1]));
    ++counts.at(static_cast<std::size_t>(genome[1]));
  }
  EXPECT_NEAR(mean / 4000.0, 0.2, 0.02);
  for (int v = 2; v <= 9; ++v) EXPECT_NEAR(counts[v], 500, 100) << v;  // every integer, evenly
}

TEST(EvolveGa, NextPopulationKeepsElitesAndBounds) {
  EvolveSpec spec = two_gene_spec();
  spec.elites = 2;
  Rng init(3, StreamPurpose::kEvolve);
  const auto population = initial_population(spec, init);
  std::vector<double> fitness;
  for (const auto& genome : population) fitness.push_back(genome[0]);  // larger p_s is better
  const auto order = rank_by_score(fitness);
  Rng rng(4, StreamPurpose::kEvolve);
  const auto next = next_population(spec, population, fitness, rng);
  ASSERT_EQ(next.size(), population.size());
  EXPECT_EQ(next[0], population[order[0]]);
  EXPECT_EQ(next[1], population[order[1]]);
  for (const auto& genome : next) {
    EXPECT_GE(genome[0], 0.0);
    EXPECT_LE(genome[0], 1.0);
    EXPECT_GE(genome[1], 2.0);
    EXPECT_LE(genome[1], 9.0);
    EXPECT_EQ(genome[1], std::round(genome[1]));
  }
  Rng again(4, StreamPurpose::kEvolve);
  EXPECT_EQ(next_population(spec, population, fitness, again), next);
}

double mean_first_gene(const std::vector<Genome>& population) {
  double sum = 0.0;
  for (const auto& genome : population) sum += genome[0];
  return sum / static_cast<double>(population.size());
}

TEST(EvolveGa, SelectionFavoursBetterGenomesBothWays) {
  for (const auto selection : {Selection::kTournament, Selection::kRoulette})
    for (const auto fitness_kind : {FitnessKind::kDelivered, FitnessKind::kCompletionTime}) {
      EvolveSpec spec = two_gene_spec();
      spec.selection = selection;
      spec.fitness = fitness_kind;
      spec.mutation_rate = 0.0;
      spec.crossover_rate = 0.0;
      spec.elites = 0;
      spec.population = 4000;  // roulette with linear scaling is gentle: expect about +0.03
      Rng init(5, StreamPurpose::kEvolve);
      const auto population = initial_population(spec, init);
      std::vector<double> fitness;  // better = larger p_s in both directions
      for (const auto& genome : population)
        fitness.push_back(spec.maximise() ? genome[0] : 1.0 - genome[0]);
      Rng rng(6, StreamPurpose::kEvolve);
      const auto next = next_population(spec, population, fitness, rng);
      EXPECT_GT(mean_first_gene(next), mean_first_gene(population) + 0.015)
          << static_cast<int>(selection) << " " << static_cast<int>(fitness_kind);
    }
}

TEST(EvolveGa, RouletteWeightsAreScaledLinearly) {
  const std::vector<double> scores = {10.0, 11.0, 12.0, 13.0, 14.0};
  const auto weights = roulette_weights(scores);
  double sum = 0.0;
  for (const double w : weights) {
    EXPECT_GE(w, 0.0);
    sum += w;
  }
  const double mean = sum / 5.0;
  // Shifted scores 0..4 (mean 2): the best weighs 1.2 x the mean and the mean is kept.
  EXPECT_NEAR(mean, 2.0, 1e-12);
  EXPECT_NEAR(weights[4], 1.2 * mean, 1e-12);
  EXPECT_TRUE(std::is_sorted(weights.begin(), weights.end()));
  const auto equal = roulette_weights({3.0, 3.0, 3.0});
  EXPECT_EQ(equal, (std::vector<double>{1.0, 1.0, 1.0}));
}

TEST(EvolveGa, DiversityIsZeroForClonesAndGrowsWithSpread) {
  const EvolveSpec spec = two_gene_spec();
  const std::vector<Genome> clones(5, Genome{0.3, 4.0});
  EXPECT_DOUBLE_EQ(population_diversity(spec, clones), 0.0);
  const std::vector<Genome> corners = {{0.0, 2.0}, {1.0, 9.0}};
  EXPECT_DOUBLE_EQ(population_diversity(spec, corners), 1.0);
  const std::vector<Genome> closer = {{0.4, 5.0}, {0.6, 6.0}};
  EXPECT_LT(population_diversity(spec, closer), 0.5);
}

}  // namespace
}  // namespace sf
