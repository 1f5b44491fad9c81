#include "clustering/circle_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/rng.h"

namespace sf {
namespace {

bool boxes_touch(const Circle& c, Vec2 lo, Vec2 hi) {
  return c.center.x + c.radius_m >= lo.x && c.center.x - c.radius_m <= hi.x &&
         c.center.y + c.radius_m >= lo.y && c.center.y - c.radius_m <= hi.y;
}

/// Every circle whose bounding box meets the query box must be reported at least once.
void expect_complete(const CircleIndex& index, const std::vector<Circle>& circles, Rng& rng) {
  for (int q = 0; q < 200; ++q) {
    const Vec2 c{rng.uniform(-25, 25), rng.uniform(-25, 25)};
    const double half = q % 4 == 0 ? 0.0 : rng.uniform(0, 3);  // point queries too
    const Vec2 lo = c - Vec2{half, half};
    const Vec2 hi = c + Vec2{half, half};
    std::vector<std::uint32_t> got;
    index.for_each_candidate(lo, hi, [&](std::uint32_t k) { got.push_back(k); });
    std::sort(got.begin(), got.end());
    for (std::uint32_t k = 0; k < circles.size(); ++k) {
      if (!boxes_touch(circles[k], lo, hi)) continue;
      ASSERT_TRUE(std::binary_search(got.begin(), got.end(), k)) << "circle " << k;
    }
  }
}

TEST(CircleIndex, ReportsEveryNearbyCircleAfterChangesAndAppends) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Rng rng(seed);
    std::vector<Circle> circles(rng.below(300));
    for (Circle& c : circles) {
      c = {{rng.uniform(-20, 20), rng.uniform(-20, 20)}, rng.uniform(0.0, seed % 5 ? 1.5 : 12.0)};
    }
    CircleIndex index;
    index.rebuild(circles, 0.751);
    expect_complete(index, circles, rng);
    // Grow, move or shrink some circles, then append new ones.
    for (std::size_t k = 0; k < circles.size(); k += 3) {
      circles[k].center += Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)};
      circles[k].radius_m *= rng.uniform(0.5, 2.0);
      index.note_changed(static_cast<std::uint32_t>(k), circles[k]);
    }
    for (int a = 0; a < 20; ++a) {
      circles.push_back({{rng.uniform(-30, 30), rng.uniform(-30, 30)}, rng.uniform(0, 2)});
      index.note_changed(static_cast<std::uint32_t>(circles.size() - 1), circles.back());
    }
    expect_complete(index, circles, rng);
  }
}

TEST(CircleIndex, EmptyAndEarlyStop) {
  CircleIndex index;
  index.rebuild({}, 1.0);
  int calls = 0;
  index.for_each_candidate({0, 0}, {1, 1}, [&](std::uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  const std::vector<Circle> circles = {{{0, 0}, 1}, {{0.5, 0}, 1}, {{0, 0.5}, 1}};
  index.rebuild(circles, 1.0);
  index.for_each_candidate({0, 0}, {0, 0}, [&](std::uint32_t) { return ++calls < 2; });
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace sf
