#include "controllers/arpc/repulsive_memory.h"

namespace sf {

void RepulsiveMemory::configure(std::size_t capacity) {
  capacity_ = capacity;
  points_.clear();
  points_.reserve(capacity);
  oldest_ = 0;
}

bool RepulsiveMemory::any_within(Vec2 p, double min_distance_m) const {
  const double min_sq = min_distance_m * min_distance_m;
  for (const Vec2 q : points_)
    if (distance_sq(p, q) < min_sq) return true;
  return false;
}

bool RepulsiveMemory::record(Vec2 p, double alpha_m) {
  if (any_within(p, alpha_m)) return false;
  if (!full()) {
    points_.push_back(p);
    return true;
  }
  points_[oldest_] = p;
  oldest_ = (oldest_ + 1) % capacity_;
  return true;
}

std::pair<std::span<const Vec2>, std::span<const Vec2>> RepulsiveMemory::chronological() const {
  const std::span<const Vec2> all(points_);
  return {all.subspan(oldest_), all.first(oldest_)};
}

void RepulsiveMemory::clear() {
  points_.clear();
  oldest_ = 0;
}

}  // namespace sf
