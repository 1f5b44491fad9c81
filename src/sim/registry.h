#pragma once
// The algorithms built into swarmforage: one row each. Adding an algorithm is its folder under
// src/controllers/ plus one row (and its header) here; nothing else names it
// (docs/adding-an-algorithm.md). The rows' order is the order of the algorithms' sections in
// printed configurations, configuration hashes and store columns: append, never reorder.
#include "controllers/arpc/arpc_controller.h"
#include "controllers/cpfa/cpfa_controller.h"
#include "controllers/ddsa/ddsa_controller.h"
#include "controllers/gpfa/gpfa_controller.h"
#include "sim/algorithm_table.h"

namespace sf {

using Registry = AlgorithmTable<
    //        name    section  parameters  controller
    Algorithm<"cpfa", "cpfa", CpfaParams, CpfaController>,
    Algorithm<"gpfa", "gpfa", GpfaParams, GpfaController>,
    Algorithm<"arpc", "arpc", ArpcParams, ArpcController>,
    Algorithm<"ddsa", "ddsa", DdsaParams, DdsaController>>;

}  // namespace sf
