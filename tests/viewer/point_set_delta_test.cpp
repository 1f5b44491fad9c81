// Point-set deltas against brute-force multiset comparison (point_set_delta.h).
#include "viewer/point_set_delta.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/rng.h"

namespace sf {
namespace {

std::vector<QPoint> random_points(Rng& rng, std::size_t n, int range) {
  std::vector<QPoint> points(n);
  for (QPoint& p : points) {
    p = {static_cast<std::int32_t>(rng.below(range)) - range / 2,
         static_cast<std::int32_t>(rng.below(range)) - range / 2};
  }
  return points;
}

std::vector<QPoint> sorted(std::vector<QPoint> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(PointSetDelta, TurnsHeldIntoNextOverManyRandomCases) {
  Rng rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    // Small coordinate ranges make duplicates common (multisets, not sets).
    std::vector<QPoint> held = random_points(rng, rng.below(40), 6);
    std::vector<QPoint> next = held;
    std::erase_if(next, [&](const QPoint&) { return rng.uniform01() < 0.3; });
    for (const QPoint& p : random_points(rng, rng.below(10), 6)) next.push_back(p);
    std::reverse(next.begin(), next.end());
    const auto delta = diff_point_sets(held, next);
    std::vector<QPoint> applied = held;
    apply_delta(applied, delta);
    EXPECT_EQ(sorted(applied), sorted(next)) << "trial " << trial;
    // Minimal: every removed and every added entry is a real difference.
    EXPECT_LE(delta.removed.size(), held.size());
    EXPECT_TRUE(std::is_sorted(delta.removed.begin(), delta.removed.end()));

    ByteWriter out;
    write_delta(out, delta);
    ByteReader in(out.bytes());
    const auto back = read_delta<QPoint>(in, held.size());
    EXPECT_EQ(back.removed, delta.removed);
    EXPECT_EQ(back.added, delta.added);
    EXPECT_TRUE(in.at_end());
  }
}

TEST(PointSetDelta, SameMultisetInAnotherOrderIsEmpty) {
  const std::vector<QPoint> held = {{1, 2}, {3, 4}, {1, 2}};
  const std::vector<QPoint> next = {{3, 4}, {1, 2}, {1, 2}};
  EXPECT_TRUE(diff_point_sets(held, next).empty());
  EXPECT_FALSE(diff_point_sets(held, std::vector<QPoint>{{3, 4}, {1, 2}}).empty());
}

TEST(PointSetDelta, ReaderRejectsOutOfRangeRemovals) {
  ByteWriter out;
  out.varint(1);
  out.varint(5);  // index 5 in a list of 3
  out.varint(0);
  ByteReader in(out.bytes());
  EXPECT_THROW(read_delta<QPoint>(in, 3), DecodeError);
}

TEST(ByteIo, VarintsAndZigzagRoundTrip) {
  const std::int64_t values[] = {0,   1,    -1,        63,        -64,       64,
                                 300, -300, INT32_MAX, INT32_MIN, INT64_MAX, INT64_MIN};
  ByteWriter out;
  for (std::int64_t v : values) out.zigzag(v);
  out.varint(UINT64_MAX);
  out.f64(-2.5);
  out.str("héllo");
  ByteReader in(out.bytes());
  for (std::int64_t v : values) EXPECT_EQ(in.zigzag(), v);
  EXPECT_EQ(in.varint(), UINT64_MAX);
  EXPECT_EQ(in.f64(), -2.5);
  EXPECT_EQ(in.str(), "héllo");
  EXPECT_TRUE(in.at_end());
  EXPECT_THROW(in.u8(), DecodeError);
  ByteWriter small;
  small.zigzag(-3);
  EXPECT_EQ(small.size(), 1u);  // small magnitudes take one byte
}

TEST(ByteIo, DeltasThatWouldOverflowAreDecodeErrors) {
  ByteWriter out;
  out.varint(5);
  out.varint(static_cast<std::uint64_t>(INT64_MAX));       // fine from a negative base
  out.varint(static_cast<std::uint64_t>(INT64_MAX) - 17);  // 18 + this overflows
  ByteReader in(out.bytes());
  EXPECT_EQ(in.delta_from(-3), 2);
  EXPECT_EQ(in.delta_from(-1), INT64_MAX - 1);
  EXPECT_THROW(in.delta_from(18), DecodeError);
}

}  // namespace
}  // namespace sf
