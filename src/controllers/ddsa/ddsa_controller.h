#pragma once
// DDSA, the Distributed Deterministic Spiral Search of Fricke et al. (IROS 2016): robot i of R
// follows its own square spiral around the nest, the R spirals interlocking so that together
// they lay tracks one gap apart; after a pickup the robot delivers and drives back to where it
// picked up, then continues its spiral. Legs are clipped to the forage square; once a whole
// circuit lies outside, the robot falls back (ddsa.after_spiral). docs/fidelity.md "DDSA".
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controllers/cpfa/cpfa_robot.h"
#include "motion/spiral.h"
#include "sim/sim_config.h"
#include "sim/snapshot.h"

namespace sf {

/// DDSA's nest keeps no search state; it only counts deliveries for telemetry.
class DdsaNest {
 public:
  explicit DdsaNest(const SimConfig&) {}
  void pre_step(const TickClock&) {}
  void post_step(const TickClock&) {}
  void note_delivery(bool fallback) { ++(fallback ? fallback_deliveries_ : spiral_deliveries_); }
  void note_spiral_finished() { ++spirals_finished_; }
  void fill_snapshot(Snapshot&) const {}
  void append_extras(std::vector<std::pair<std::string, double>>& extras) const;

 private:
  std::int64_t spiral_deliveries_ = 0;
  std::int64_t fallback_deliveries_ = 0;
  std::int64_t spirals_finished_ = 0;  ///< reported by robots at the nest
};

enum class DdsaMode : std::uint8_t { kToSpiral, kSpiral, kReturning, kFallback };
inline constexpr std::array<std::string_view, 7> kDdsaStateNames = {
    "to_spiral",          "spiralling",         "returning",         "fallback_departing",
    "fallback_searching", "fallback_returning", "fallback_surveying"};

struct DdsaRobot {
  CpfaRobot cpfa;  ///< pickup bookkeeping; the whole state machine in fallback
  DdsaMode mode = DdsaMode::kToSpiral;
  SquareSpiral spiral;
  Vec2 resume;                 ///< where the spiral is taken up again (pickup point, or the nest)
  bool target_pending = true;  ///< `resume` still has to be set as the mover's target
  bool finish_unreported = false;
};

class DdsaController {
 public:
  using Nest = DdsaNest;
  DdsaController(const SimConfig& config, std::int64_t robots);

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  std::uint8_t state_index(std::uint32_t robot) const;
  static std::span<const std::string_view> state_names() { return kDdsaStateNames; }
  void fill_snapshot(Snapshot&) const {}
  const DdsaRobot& robot(std::uint32_t i) const { return robots_[i]; }

 private:
  SquareSpiral fresh_spiral(std::uint32_t robot) const;
  void to_spiral(DdsaRobot& r, const CpfaStep& s);
  void spiral(std::uint32_t robot, const CpfaStep& s);
  void returning(DdsaRobot& r, const CpfaStep& s, Nest* nest);
  void fallback(DdsaRobot& r, const CpfaStep& s, Nest* nest);

  const DdsaParams* params_;
  CpfaConstants constants_;
  std::int64_t robot_count_;
  std::vector<DdsaRobot> robots_;
};

}  // namespace sf
