#pragma once
// A robot's repulsive-pheromone memory for one trip: the positions it recorded, at least
// alpha apart. Bounded (the paper: at most lambda points, the oldest overwritten) or
// unbounded (the authors' code, whose cap never applied). No allocation once a bounded
// memory is configured.
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "core/vec2.h"

namespace sf {

class RepulsiveMemory {
 public:
  /// capacity 0 = unbounded.
  void configure(std::size_t capacity);
  /// Stores p if it is at least alpha_m from every point held now (overwritten points are
  /// forgotten). A full bounded memory overwrites its oldest point. Returns true if stored.
  bool record(Vec2 p, double alpha_m);
  /// True when a bounded memory holds `capacity` points.
  bool full() const { return capacity_ > 0 && points_.size() == capacity_; }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  /// The held points oldest first, as two runs (the second is empty until the buffer wraps).
  std::pair<std::span<const Vec2>, std::span<const Vec2>> chronological() const;
  /// True if some held point is closer than min_distance_m to p.
  bool any_within(Vec2 p, double min_distance_m) const;
  void clear();

 private:
  std::vector<Vec2> points_;
  std::size_t capacity_ = 0;
  std::size_t oldest_ = 0;  ///< index of the oldest point once full
};

}  // namespace sf
