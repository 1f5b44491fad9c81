#pragma once
// The genetic algorithm's operators, as pure functions of the population, the fitness and a
// random stream (so a generation is reproducible from a checkpoint). As in the CPFA-ARGoS
// evolver: non-overlapping generations with optional elites, roulette (linear fitness
// scaling) or tournament selection, uniform crossover of parent pairs, Gaussian mutation per
// gene with an absolute sigma, clamped or reflected at the bounds.
#include <cstddef>
#include <vector>

#include "core/rng.h"
#include "evolve/evolve_spec.h"

namespace sf {

/// Gene values in the order of EvolveSpec::genes; integer genes hold whole numbers.
using Genome = std::vector<double>;

/// Each gene from its initial distribution: uniform on [min, max], or min + Exp(init_rate)
/// clipped to max.
std::vector<Genome> initial_population(const EvolveSpec& spec, Rng& rng);

/// `value` brought into [min, max] (clamped, or reflected at the bounds), then rounded for
/// integer genes.
double bound_gene(const Gene& gene, BoundMode mode, double value);

/// Larger is better: the fitness when maximising, its negation when minimising.
std::vector<double> selection_scores(const EvolveSpec& spec, const std::vector<double>& fitness);

/// Indices by descending score; ties keep the lower index first.
std::vector<std::size_t> rank_by_score(const std::vector<double>& scores);

/// Roulette weights by Goldberg's linear scaling (best = 1.2 x mean, never negative) of the
/// scores shifted to start at 0; equal weights when all scores are equal.
std::vector<double> roulette_weights(const std::vector<double>& scores);

/// The next generation: elites first (best scores, unchanged), then children of selected
/// parent pairs (crossed with crossover_rate, then mutated) until the population is full.
std::vector<Genome> next_population(const EvolveSpec& spec, const std::vector<Genome>& population,
                                    const std::vector<double>& fitness, Rng& rng);

/// Mean distance between two genomes over all pairs, each gene scaled by its range and the
/// distance divided by sqrt(genes): 0 = all identical, at most 1.
double population_diversity(const EvolveSpec& spec, const std::vector<Genome>& population);

}  // namespace sf
