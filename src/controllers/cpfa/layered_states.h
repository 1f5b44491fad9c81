#pragma once
// The states a CPFA-derived algorithm shows (viewer legend, robot_ticks_<state> telemetry) when
// it layers modes of its own over CPFA's state machine. Its robots are in one mode at a time;
// one mode, `kCpfaMode`, means "CPFA's state machine runs" and is shown as CPFA's four states.
// State indices follow the modes in enum order, the CPFA mode expanding into four: GPFA and ARPC
// put it first (CPFA's states 0-3, then their own modes), DDSA last (its modes, then CPFA's as
// the fallback). The names are spelled out by each algorithm (they are telemetry keys) and
// checked here: the CPFA mode's four must end in CPFA's names, in CPFA's order.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "controllers/cpfa/cpfa_robot.h"

namespace sf {

template <class Mode, Mode kCpfaMode, std::size_t kModes>
class LayeredStates {
 public:
  static constexpr std::size_t kStates = kModes + kCpfaStateNames.size() - 1;

  consteval explicit LayeredStates(std::array<std::string_view, kStates> names) : names_(names) {
    for (std::size_t s = 0; s < kCpfaStateNames.size(); ++s)
      if (!names_[kCpfaIndex + s].ends_with(kCpfaStateNames[s]))
        throw "the CPFA mode's state names must end in CPFA's, in CPFA's order";
  }

  std::span<const std::string_view> names() const { return names_; }

  /// The state shown for a robot in `mode` whose CPFA state machine is in `state`.
  static constexpr std::uint8_t index(Mode mode, CpfaState state) {
    const auto m = static_cast<std::uint8_t>(mode);
    if (m < kCpfaIndex) return m;
    if (m == kCpfaIndex) return static_cast<std::uint8_t>(kCpfaIndex + static_cast<int>(state));
    return static_cast<std::uint8_t>(m + kCpfaStateNames.size() - 1);
  }

 private:
  static constexpr std::uint8_t kCpfaIndex = static_cast<std::uint8_t>(kCpfaMode);
  std::array<std::string_view, kStates> names_;
};

}  // namespace sf
