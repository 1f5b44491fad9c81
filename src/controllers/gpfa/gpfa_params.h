#pragma once
// GPFA (grid-based CPFA) parameters. Owned by the GPFA controller; see docs/fidelity.md.
#include "core/fields.h"

namespace sf {

struct GpfaParams {
  double cell_size_m = 1.0;  ///< side of a visit-grid cell

  void visit_fields(FieldVisitor& v) {
    v.real("cell_size_m", cell_size_m, {0.05, 1000.0, true}, "m", "side of a visit-grid cell");
  }
};

}  // namespace sf
