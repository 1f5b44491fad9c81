// Variants as parameter sets: "auto" / -1 knobs follow arpc.variant, explicit keys override,
// inconsistent sentinels are rejected with the key named.
#include "controllers/arpc/arpc_settings.h"

#include <gtest/gtest.h>

#include "config/config.h"
#include "sim/sim_config.h"

namespace sf {
namespace {

TEST(ArpcSettings, PaperVariantDefaults) {
  SimConfig c;
  const ArpcSettings s = resolve_arpc_settings(controller_context(c), c.params<ArpcParams>());
  EXPECT_TRUE(s.bounded_memory);
  EXPECT_EQ(s.lambda, 50);
  EXPECT_NEAR(s.tau_m, 0.005 * 196.0, 1e-12);
  EXPECT_NEAR(s.map.tau, 0.98, 1e-12);
  EXPECT_NEAR(s.map.eps_m(), 0.751, 1e-12);
  EXPECT_EQ(s.map.merge_rule, MergeRule::kPaperEquation1);
  EXPECT_EQ(s.map.overlap_rule, OverlapRule::kCirclesIntersect);
  EXPECT_FALSE(s.map.absorb_within_slack);
  EXPECT_EQ(s.record_period_ticks, 32);  // rho = 2 s at 16 ticks/s
  EXPECT_EQ(s.update_period_ticks, 80);  // 5 s
  EXPECT_EQ(s.repulsion_ramp_s, 0.0);
  EXPECT_FALSE(s.empty_map_repulsion);
  EXPECT_FALSE(s.delete_worst_cluster);
  EXPECT_FALSE(s.forced_clusters);
  EXPECT_EQ(s.mission_timeout_s, 0.0);
  EXPECT_FALSE(s.archimedean_spiral);
  EXPECT_EQ(s.spiral_delay_steps, 0);
  EXPECT_FALSE(s.wall_targets_after_spiral);
  EXPECT_FALSE(s.informed_lost_spiral);
  EXPECT_FALSE(s.start_searching);
  EXPECT_TRUE(s.survey);
  EXPECT_TRUE(s.stop_on_pickup);  // "immediately returns" (docs/fidelity.md)
  EXPECT_FALSE(s.lost_persists);
}

TEST(ArpcSettings, AuthorsCodeVariantDefaults) {
  SimConfig c;
  c.params<ArpcParams>().variant = ArpcVariant::kAuthorsCode;
  const ArpcSettings s = resolve_arpc_settings(controller_context(c), c.params<ArpcParams>());
  EXPECT_FALSE(s.bounded_memory);
  EXPECT_NEAR(s.map.eps_m(), 0.4, 1e-12);
  EXPECT_NEAR(s.map.alpha_m, 0.75, 1e-12);  // alpha still weighs Equation 1 if chosen
  EXPECT_EQ(s.map.merge_rule, MergeRule::kAuthorsCode);
  EXPECT_EQ(s.map.overlap_rule, OverlapRule::kCentreInsideSlack);
  EXPECT_TRUE(s.map.absorb_within_slack);
  EXPECT_EQ(s.repulsion_ramp_s, 120.0);
  EXPECT_TRUE(s.empty_map_repulsion);
  EXPECT_TRUE(s.delete_worst_cluster);
  EXPECT_TRUE(s.forced_clusters);
  EXPECT_EQ(s.mission_timeout_s, 600.0);
  EXPECT_TRUE(s.stale_mission_cluster);
  EXPECT_TRUE(s.archimedean_spiral);
  EXPECT_EQ(s.spiral_delay_steps, 6);
  EXPECT_TRUE(s.spiral_give_up);
  EXPECT_TRUE(s.wall_targets_after_spiral);
  EXPECT_TRUE(s.informed_lost_spiral);
  EXPECT_TRUE(s.start_searching);
  EXPECT_FALSE(s.survey);
  EXPECT_TRUE(s.stop_on_pickup);
  EXPECT_TRUE(s.lost_persists);
}

TEST(ArpcSettings, ExplicitKeysOverrideTheVariantInAnyOrder) {
  for (const bool variant_last : {false, true}) {
    SimConfig c;
    auto set_variant = [&] { apply_override(c, "arpc.variant=authors-code"); };
    if (!variant_last) set_variant();
    apply_override(c, "arpc.memory=ring-buffer");
    apply_override(c, "arpc.eps_m=0.6");
    apply_override(c, "arpc.spiral=square");
    apply_override(c, "arpc.forced_clusters=off");
    apply_override(c, "arpc.repulsion_ramp_s=0");
    apply_override(c, "arpc.stop_on_pickup=off");
    apply_override(c, "arpc.lost_persists=off");
    if (variant_last) set_variant();
    const ArpcSettings s = resolve_arpc_settings(controller_context(c), c.params<ArpcParams>());
    EXPECT_TRUE(s.bounded_memory);
    EXPECT_NEAR(s.map.eps_m(), 0.6, 1e-12);
    EXPECT_FALSE(s.archimedean_spiral);
    EXPECT_FALSE(s.forced_clusters);
    EXPECT_EQ(s.repulsion_ramp_s, 0.0);
    EXPECT_FALSE(s.stop_on_pickup);
    EXPECT_FALSE(s.lost_persists);
    EXPECT_TRUE(s.wall_targets_after_spiral);  // untouched knobs still follow the variant
  }
}

TEST(ArpcSettings, TauFollowsTheArenaAndTheMergeFractionCanDiffer) {
  SimConfig c;
  c.arena.size_m = 10.0;
  c.params<ArpcParams>().merge_tau_area_fraction = 0.01;  // the §4 reading
  const ArpcSettings s = resolve_arpc_settings(controller_context(c), c.params<ArpcParams>());
  EXPECT_NEAR(s.tau_m, 0.5, 1e-12);
  EXPECT_NEAR(s.map.tau, 1.0, 1e-12);
}

TEST(ArpcSettings, InconsistentSentinelsAreRejectedWithTheKey) {
  SimConfig c;
  c.params<ArpcParams>().eps_m = -0.5;
  EXPECT_NE(c.params<ArpcParams>().problem()->find("arpc.eps_m"), std::string::npos);
  EXPECT_THROW(resolve_arpc_settings(controller_context(c), c.params<ArpcParams>()),
               std::invalid_argument);
  try {
    validate_config(c, "test");
    FAIL() << "validate_config accepted eps_m = -0.5";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("arpc.eps_m"), std::string::npos);
  }
  c.params<ArpcParams>().eps_m = -1.0;
  c.params<ArpcParams>().mission_timeout_s = -3.0;
  EXPECT_NE(c.params<ArpcParams>().problem()->find("arpc.mission_timeout_s"), std::string::npos);
  c.params<ArpcParams>().mission_timeout_s = 0.0;
  EXPECT_FALSE(c.params<ArpcParams>().problem().has_value());
  EXPECT_THROW(apply_override(c, "arpc.lambda=0"), ConfigError);
  EXPECT_THROW(apply_override(c, "arpc.survey=true"), ConfigError);  // a choice: off / on
}

}  // namespace
}  // namespace sf
