// Motion and proximity noise (noise.drive_error_sigma, turn_error_sigma, wheel_slip_sigma,
// proximity_sigma, proximity_miss_probability): their statistics, and that off means no draw.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angle.h"
#include "core/rng.h"
#include "motion/mover.h"
#include "motion/physics.h"

namespace sf {
namespace {

constexpr int kSamples = 10'000;

struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments moments(const std::vector<double>& xs) {
  Moments m;
  for (const double x : xs) m.mean += x;
  m.mean /= static_cast<double>(xs.size());
  for (const double x : xs) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(xs.size() - 1));
  return m;
}

/// Four standard deviations of a binomial count around its mean.
void expect_binomial(int count, int n, double p) {
  const double sd = std::sqrt(n * p * (1.0 - p));
  EXPECT_NEAR(count, n * p, 4.0 * sd) << "p = " << p;
}

struct MotionErrorFixture : ::testing::Test {
  MotionParams params;
  MoverConstants c = make_mover_constants(params, 16.0, 6.915);
  Rng noise_rng{1};

  /// The ticks of the first primitive a fresh mover starts toward `target` from the origin,
  /// heading 0 (plan, then pop: the reference's two idle ticks).
  std::int32_t first_primitive_ticks(Vec2 target, Rng* error_rng) {
    MoverState m;
    mover_set_target(m, c, target, false, {}, noise_rng, error_rng);
    mover_plan(m, c, {}, 0.0, error_rng);
    mover_pop(m, c, error_rng);
    return m.ticks_left;
  }

  /// Relative duration errors ticks / planned - 1 over many primitives.
  Moments duration_errors(Vec2 target, std::int32_t planned) {
    Rng error_rng(7, StreamPurpose::kMotionError, 0);
    std::vector<double> errors;
    for (int k = 0; k < kSamples; ++k)
      errors.push_back(first_primitive_ticks(target, &error_rng) / double(planned) - 1.0);
    return moments(errors);
  }
};

TEST_F(MotionErrorFixture, WithoutAnErrorStreamPrimitivesRunAsPlanned) {
  c.drive_error_sigma = 0.3;  // set, but no stream: nothing is drawn
  EXPECT_EQ(first_primitive_ticks({1.0, 0.0}, nullptr), forward_ticks(c, 1.0));
  c.drive_error_sigma = 0.0;
  Rng error_rng(3), untouched(3);
  EXPECT_EQ(first_primitive_ticks({1.0, 0.0}, &error_rng), forward_ticks(c, 1.0));
  EXPECT_EQ(error_rng.next_u64(), untouched.next_u64());  // sigma 0: no draw
}

TEST_F(MotionErrorFixture, DriveDurationsHaveTheConfiguredRelativeError) {
  c.drive_error_sigma = 0.1;
  const std::int32_t planned = first_primitive_ticks({2.0, 0.0}, nullptr);
  ASSERT_EQ(planned, 200);  // rounding to whole ticks is negligible
  const Moments m = duration_errors({2.0, 0.0}, planned);
  EXPECT_NEAR(m.mean, 0.0, 4.0 * 0.1 / std::sqrt(kSamples));
  EXPECT_NEAR(m.sd, 0.1, 0.003);
}

TEST_F(MotionErrorFixture, TurnDurationsHaveTheConfiguredRelativeError) {
  c.turn_error_sigma = 0.05;
  c.drive_error_sigma = 0.0;
  // Target almost behind: a ~180 degree turn of 38 ticks.
  const std::int32_t planned = first_primitive_ticks({-1.0, 0.001}, nullptr);
  ASSERT_EQ(planned, 38);
  const Moments m = duration_errors({-1.0, 0.001}, planned);
  EXPECT_NEAR(m.mean, 0.0, 4.0 * 0.06 / std::sqrt(kSamples));
  // Rounding to whole ticks adds variance 1/12 tick^2.
  const double expected_sd = std::sqrt(0.05 * 0.05 + 1.0 / 12.0 / (planned * planned));
  EXPECT_NEAR(m.sd, expected_sd, 0.03 * expected_sd);
}

TEST_F(MotionErrorFixture, ADurationErrorNeverCancelsAPrimitive) {
  c.drive_error_sigma = 1.0;
  Rng error_rng(5);
  for (int k = 0; k < 1000; ++k) EXPECT_GE(first_primitive_ticks({0.2, 0.0}, &error_rng), 1);
}

/// kSamples bodies driving straight along x for `ticks` ticks (ideal drive) with wheel slip.
struct SlipRun {
  std::vector<Vec2> positions = std::vector<Vec2>(kSamples);
  std::vector<double> headings = std::vector<double>(kSamples, 0.0);
  std::vector<Vec2> dirs = std::vector<Vec2>(kSamples, Vec2{1.0, 0.0});
  std::vector<MoverState> movers = std::vector<MoverState>(kSamples);
  std::vector<Primitive> applied = std::vector<Primitive>(kSamples, Primitive::kForward);
  std::vector<Rng> rngs;

  SlipRun(Primitive wheels, int ticks, double sigma) {
    MotionParams params;
    params.drive_model = DriveModel::kIdeal;
    const MoverConstants c = make_mover_constants(params, 16.0, 6.915);
    const TickMotionTable table = make_tick_motion_table(c, 1.0 / 16.0, 0.14);
    for (int i = 0; i < kSamples; ++i) rngs.emplace_back(9, StreamPurpose::kMotionError, i);
    for (auto& m : movers) m.wheels = wheels;
    for (int t = 0; t < ticks; ++t)
      integrate_primitives_with_slip(positions, headings, dirs, movers, applied, table, 0.14, sigma,
                                     rngs);
  }
};

TEST(WheelSlip, AStraightDriveFallsShortByTheMeanSlip) {
  constexpr int kTicks = 16;  // 0.16 m
  constexpr double kSigma = 0.1;
  const SlipRun run(Primitive::kForward, kTicks, kSigma);
  std::vector<double> along, headings;
  for (int i = 0; i < kSamples; ++i) {
    along.push_back(run.positions[i].x / 0.16);
    headings.push_back(run.headings[i]);
  }
  // E|N(0, sigma)| = sigma sqrt(2 / pi) of each wheel's travel is lost (clipping at 1 is
  // beyond 10 sigma here).
  const double expected = 1.0 - kSigma * std::sqrt(2.0 / kPi);
  const Moments a = moments(along);
  EXPECT_NEAR(a.mean, expected, 0.002);
  EXPECT_LT(a.mean, 1.0);
  // Unequal slip veers the robots, to either side alike.
  const Moments h = moments(headings);
  EXPECT_NEAR(h.mean, 0.0, 4.0 * h.sd / std::sqrt(kSamples));
  EXPECT_GT(h.sd, 0.01);
  for (int i = 0; i < kSamples; ++i)
    EXPECT_NEAR(run.dirs[i].angle(), run.headings[i], 1e-12);  // cached vector kept in step
}

TEST(WheelSlip, ABodyAtRestDrawsNothingAndSlipIsClipped) {
  SlipRun rest(Primitive::kStop, 3, 0.5);
  // applied starts as kForward: the first tick moves (ideal: the current command only, here
  // kStop = nothing), so every body stays put and no stream advanced.
  for (int i = 0; i < kSamples; ++i) {
    EXPECT_EQ(rest.positions[i].norm(), 0.0);
    EXPECT_EQ(rest.rngs[i].next_u64(), Rng(9, StreamPurpose::kMotionError, i).next_u64());
  }
  const SlipRun heavy(Primitive::kForward, 4, 1.0);
  for (int i = 0; i < kSamples; ++i) {
    EXPECT_GE(heavy.positions[i].x, -1e-12);  // a wheel loses at most all its travel
    EXPECT_LE(heavy.positions[i].norm(), 0.04 + 1e-12);
  }
}

TEST(ProximityNoise, ReadingsHaveTheConfiguredErrorAndStayInUnitRange) {
  Rng rng(11, StreamPurpose::kProximityNoise, 0);
  const ProximityNoise noise{0.05, 0.0, &rng};
  std::vector<double> errors;
  for (int k = 0; k < kSamples; ++k) errors.push_back(noise.apply(0.5) - 0.5);
  const Moments m = moments(errors);
  EXPECT_NEAR(m.mean, 0.0, 4.0 * 0.05 / std::sqrt(kSamples));
  EXPECT_NEAR(m.sd, 0.05, 0.03 * 0.05);
  const ProximityNoise wide{0.5, 0.0, &rng};
  for (int k = 0; k < kSamples; ++k) {
    const double r = wide.apply(0.9);
    EXPECT_GE(r, 0.0);
    EXPECT_LE(r, 1.0);
  }
}

TEST(ProximityNoise, MissesFollowTheirProbability) {
  Rng rng(12, StreamPurpose::kProximityNoise, 0);
  for (const double p : {0.05, 0.3, 0.9}) {
    const ProximityNoise noise{0.0, p, &rng};
    int misses = 0;
    for (int k = 0; k < kSamples; ++k) misses += noise.apply(0.7) == 0.0;
    expect_binomial(misses, kSamples, p);
  }
}

TEST(ProximityNoise, TheRingReadsNothingFromEmptySpaceAndNoisyReadingsNearby) {
  const ProximityRing ring(0.085, 0.1);
  const std::vector<Vec2> dirs = {{1.0, 0.0}, {1.0, 0.0}};
  const std::vector<std::uint32_t> other = {1};
  Rng rng(13), untouched(13);
  const ProximityNoise noise{0.1, 0.2, &rng};
  // Out of range: zero, exactly, and nothing drawn (no ghost obstacles).
  const std::vector<Vec2> far = {{0.0, 0.0}, {1.0, 0.0}};
  EXPECT_EQ(ring.collision_vector(0, far, dirs, other, &noise).norm(), 0.0);
  EXPECT_EQ(rng.next_u64(), untouched.next_u64());
  // In range ahead: the noisy vector differs from the exact one but still points ahead on
  // average.
  const std::vector<Vec2> near = {{0.0, 0.0}, {0.22, 0.0}};
  const Vec2 exact = ring.collision_vector(0, near, dirs, other);
  ASSERT_GT(exact.x, 0.0);
  double sum_x = 0.0;
  int different = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vec2 v = ring.collision_vector(0, near, dirs, other, &noise);
    sum_x += v.x;
    different += !(v == exact);
  }
  EXPECT_GT(different, 900);
  EXPECT_GT(sum_x, 0.0);
}

}  // namespace
}  // namespace sf
