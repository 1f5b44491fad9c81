#include "evolve/evolve_ga.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf {

namespace {

/// GAlib's default linear-scaling multiplier: the best genome gets 1.2 x the mean weight.
constexpr double kScalingMultiplier = 1.2;

double initial_value(const Gene& gene, Rng& rng) {
  if (gene.init == GeneInit::kExponential)
    return bound_gene(gene, BoundMode::kClamp, gene.min + rng.exponential(gene.init_rate));
  if (gene.integer) {  // every whole number in [min, max] equally likely
    const auto span = static_cast<std::uint64_t>(std::llround(gene.max - gene.min)) + 1;
    return gene.min + static_cast<double>(rng.below(span));
  }
  return rng.uniform(gene.min, gene.max);
}

void mutate(const EvolveSpec& spec, Genome& genome, Rng& rng) {
  for (std::size_t g = 0; g < genome.size(); ++g) {
    if (rng.uniform01() >= spec.mutation_rate) continue;
    const Gene& gene = spec.genes[g];
    genome[g] = bound_gene(gene, spec.bounds, genome[g] + rng.normal(0.0, gene.sigma));
  }
}

void uniform_crossover(Genome& a, Genome& b, Rng& rng) {
  for (std::size_t g = 0; g < a.size(); ++g)
    if (rng.uniform01() < 0.5) std::swap(a[g], b[g]);
}

std::size_t tournament(const std::vector<double>& scores, std::int64_t size, Rng& rng) {
  std::size_t best = rng.below(scores.size());
  for (std::int64_t k = 1; k < size; ++k) {
    const std::size_t other = rng.below(scores.size());
    if (scores[other] > scores[best]) best = other;
  }
  return best;
}

std::size_t roulette(const std::vector<double>& weights, double total, Rng& rng) {
  double target = rng.uniform01() * total;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    target -= weights[i];
    if (target < 0.0) return i;
  }
  return weights.size() - 1;  // rounding at the top end
}

}  // namespace

std::vector<Genome> initial_population(const EvolveSpec& spec, Rng& rng) {
  std::vector<Genome> population(static_cast<std::size_t>(spec.population));
  for (auto& genome : population) {
    genome.reserve(spec.genes.size());
    for (const auto& gene : spec.genes) genome.push_back(initial_value(gene, rng));
  }
  return population;
}

double bound_gene(const Gene& gene, BoundMode mode, double value) {
  if (mode == BoundMode::kReflect && std::isfinite(value)) {
    const double width = gene.max - gene.min;
    double offset = std::fmod(value - gene.min, 2.0 * width);  // fold onto one period
    if (offset < 0.0) offset += 2.0 * width;
    value = gene.min + (offset <= width ? offset : 2.0 * width - offset);
  }
  value = std::clamp(value, gene.min, gene.max);
  return gene.integer ? std::round(value) : value;
}

std::vector<double> selection_scores(const EvolveSpec& spec, const std::vector<double>& fitness) {
  std::vector<double> scores = fitness;
  if (!spec.maximise())
    for (auto& s : scores) s = -s;
  return scores;
}

std::vector<std::size_t> rank_by_score(const std::vector<double>& scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  return order;
}

std::vector<double> roulette_weights(const std::vector<double>& scores) {
  const auto [lo, hi] = std::minmax_element(scores.begin(), scores.end());
  const double min = 0.0, max = *hi - *lo;
  double mean = 0.0;
  for (const double s : scores) mean += s - *lo;
  mean /= static_cast<double>(scores.size());
  std::vector<double> weights(scores.size(), 1.0);
  if (!(max > mean)) return weights;  // all equal
  double a = 0.0, b = 0.0;
  if (min > (kScalingMultiplier * mean - max) / (kScalingMultiplier - 1.0)) {
    a = (kScalingMultiplier - 1.0) * mean / (max - mean);
    b = mean * (max - kScalingMultiplier * mean) / (max - mean);
  } else {  // cannot reach the multiplier without negative weights: worst gets 0
    a = mean / (mean - min);
    b = -min * mean / (mean - min);
  }
  for (std::size_t i = 0; i < scores.size(); ++i)
    weights[i] = std::max(a * (scores[i] - *lo) + b, 0.0);
  return weights;
}

std::vector<Genome> next_population(const EvolveSpec& spec, const std::vector<Genome>& population,
                                    const std::vector<double>& fitness, Rng& rng) {
  const std::vector<double> scores = selection_scores(spec, fitness);
  const std::vector<double> weights = roulette_weights(scores);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  const auto select = [&]() -> const Genome& {
    return population[spec.selection == Selection::kTournament
                          ? tournament(scores, spec.tournament_size, rng)
                          : roulette(weights, total, rng)];
  };
  const auto size = static_cast<std::size_t>(spec.population);
  std::vector<Genome> next;
  next.reserve(size);
  const auto order = rank_by_score(scores);
  for (std::int64_t e = 0; e < spec.elites; ++e) next.push_back(population[order[e]]);
  while (next.size() < size) {
    Genome a = select();
    Genome b = select();
    if (rng.uniform01() < spec.crossover_rate) uniform_crossover(a, b, rng);
    mutate(spec, a, rng);
    mutate(spec, b, rng);
    next.push_back(std::move(a));
    if (next.size() < size) next.push_back(std::move(b));
  }
  return next;
}

double population_diversity(const EvolveSpec& spec, const std::vector<Genome>& population) {
  const std::size_t n = population.size();
  if (n < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double squared = 0.0;
      for (std::size_t g = 0; g < spec.genes.size(); ++g) {
        const double d =
            (population[i][g] - population[j][g]) / (spec.genes[g].max - spec.genes[g].min);
        squared += d * d;
      }
      sum += std::sqrt(squared / static_cast<double>(spec.genes.size()));
    }
  return sum / (0.5 * static_cast<double>(n) * static_cast<double>(n - 1));
}

}  // namespace sf
