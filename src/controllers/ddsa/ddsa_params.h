#pragma once
// DDSA (Fricke et al. 2016) parameters. See docs/fidelity.md "DDSA".
#include <array>
#include <string_view>

#include "core/fields.h"

namespace sf {

/// What a robot does once its spiral has left the arena (a whole circuit outside).
enum class DdsaAfterSpiral { kCpfa, kRestart };
inline constexpr std::array<std::string_view, 2> kDdsaAfterSpiralNames = {"cpfa", "restart"};

struct DdsaParams {
  double gap_m = 0.18;  ///< spacing between spiral legs: sqrt((2 r)^2 / 2) for r = 0.13 m
  DdsaAfterSpiral after_spiral = DdsaAfterSpiral::kCpfa;

  void visit_fields(FieldVisitor& v) {
    v.real("gap_m", gap_m, {0.01, 100.0, true}, "m", "gap between adjacent spiral legs");
    visit_enum(v, "after_spiral", after_spiral, kDdsaAfterSpiralNames,
               "once the spiral has left the arena: cpfa (CPFA's uninformed random search) or "
               "restart (drive to the nest and run the spiral again)");
  }
};

}  // namespace sf
