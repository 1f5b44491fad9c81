#pragma once
// DDSA (Fricke et al. 2016) parameters.
#include "core/fields.h"

namespace sf {

struct DdsaParams {
  double gap_m = 0.18;  ///< spacing between spiral legs: sqrt((2 r)^2 / 2) for r = 0.13 m

  void visit_fields(FieldVisitor& v) {
    v.real("gap_m", gap_m, {0.01, 100.0, true}, "m", "gap between adjacent spiral legs");
  }
};

}  // namespace sf
