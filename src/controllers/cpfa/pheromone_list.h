#pragma once
// CPFA's nest-side pheromone waypoints: laid by returning robots, decaying exponentially,
// chosen by roulette wheel in proportion to their current weight (cpfa-argos.md §5).
#include <optional>
#include <vector>

#include "core/rng.h"
#include "core/vec2.h"

namespace sf {

struct Pheromone {
  Vec2 position;
  double created_s = 0.0;
  double weight = 1.0;
};

class PheromoneList {
 public:
  PheromoneList(double decay_per_s, double threshold)
      : decay_per_s_(decay_per_s), threshold_(threshold) {}

  void lay(Vec2 position, double created_s) { items_.push_back({position, created_s, 1.0}); }
  /// w = exp(-decay * (now - created)); drops pheromones at or below the threshold.
  void decay(double now_s);
  /// Roulette-wheel choice proportional to weight; nullopt if the list is empty.
  std::optional<Vec2> choose(Rng& rng) const;
  const std::vector<Pheromone>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  double decay_per_s_;
  double threshold_;
  std::vector<Pheromone> items_;
};

/// Poisson cumulative distribution P(X <= k; lambda) = e^-lambda sum_{i<=floor(k)} lambda^i / i!.
double poisson_cdf(double k, double lambda);

}  // namespace sf
