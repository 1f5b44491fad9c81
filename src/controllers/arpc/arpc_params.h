#pragma once
// ARPC parameters (paper §4–5). Owned by the ARPC controller; see docs/fidelity.md.
#include "core/fields.h"

namespace sf {

struct ArpcParams {
  double alpha_m = 0.75;  ///< alpha: minimum distance between recorded points of one trip
  double rho_s = 2.0;     ///< rho: recording period
  std::int64_t lambda = 50;  ///< lambda: maximum recorded points per robot

  void visit_fields(FieldVisitor& v) {
    v.real("alpha_m", alpha_m, {0.001, 100.0, true}, "m", "alpha: min spacing of recorded points");
    v.real("rho_s", rho_s, {0.0625, 3600.0}, "s", "rho: recording period");
    v.integer("lambda", lambda, {1, 1'000'000}, "lambda: max recorded points per robot");
  }
};

}  // namespace sf
