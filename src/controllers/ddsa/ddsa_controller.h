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
#include <tuple>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "controllers/cpfa/cpfa_params.h"
#include "controllers/cpfa/cpfa_robot.h"
#include "controllers/cpfa/layered_states.h"
#include "controllers/ddsa/ddsa_params.h"
#include "core/layers.h"
#include "motion/spiral.h"

namespace sf {

/// DDSA's nest keeps no search state; it only counts deliveries for telemetry.
class DdsaNest {
 public:
  void pre_step(const TickClock&) {}
  void post_step(const TickClock&) {}
  void note_delivery(bool fallback) { ++(fallback ? fallback_deliveries_ : spiral_deliveries_); }
  void note_spiral_finished() { ++spirals_finished_; }
  void append_extras(Extras& extras) const;

 private:
  std::int64_t spiral_deliveries_ = 0;
  std::int64_t fallback_deliveries_ = 0;
  std::int64_t spirals_finished_ = 0;  ///< reported by robots at the nest
};

/// DDSA's own modes, then kFallback: CPFA's state machine (shown as CPFA's states, prefixed).
enum class DdsaMode : std::uint8_t { kToSpiral, kSpiral, kReturning, kFallback };
inline constexpr LayeredStates<DdsaMode, DdsaMode::kFallback, 4> kDdsaStates{
    {"to_spiral", "spiralling", "returning", "fallback_departing", "fallback_searching",
     "fallback_returning", "fallback_surveying"}};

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
  using Params = std::tuple<CpfaParams, DdsaParams>;
  using Nest = DdsaNest;
  DdsaController(const ControllerContext& context, const CpfaParams& cpfa, const DdsaParams& ddsa);
  Nest make_nest(const ControllerContext&) const { return {}; }

  void step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out);
  std::uint8_t state_index(std::uint32_t robot) const {
    return kDdsaStates.index(robots_[robot].mode, robots_[robot].cpfa.state);
  }
  static std::span<const std::string_view> state_names() { return kDdsaStates.names(); }
  static std::span<const LayerSpec> layers() { return {}; }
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
static_assert(Controller<DdsaController>);

}  // namespace sf
