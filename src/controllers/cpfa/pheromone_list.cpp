#include "controllers/cpfa/pheromone_list.h"

#include <algorithm>
#include <cmath>

namespace sf {

void PheromoneList::decay(double now_s) {
  for (auto& p : items_) p.weight = std::exp(-decay_per_s_ * (now_s - p.created_s));
  std::erase_if(items_, [&](const Pheromone& p) { return p.weight <= threshold_; });
}

std::optional<Vec2> PheromoneList::choose(Rng& rng) const {
  if (items_.empty()) return std::nullopt;
  double total = 0.0;
  for (const auto& p : items_) total += p.weight;
  double w = rng.uniform(0.0, total);
  for (const auto& p : items_) {
    if (w < p.weight) return p.position;
    w -= p.weight;
  }
  return items_.back().position;  // rounding left w >= last weight
}

double poisson_cdf(double k, double lambda) {
  const auto top = static_cast<long>(std::floor(k));
  double term = 1.0, sum = 0.0;
  for (long i = 0; i <= top; ++i) {
    if (i > 0) term *= lambda / static_cast<double>(i);
    sum += term;
  }
  return std::exp(-lambda) * sum;
}

}  // namespace sf
