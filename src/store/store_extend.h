#pragma once
// Extending a stored sweep with more replicates (docs/sweeps.md, "More replicates"). A sweep's
// run seeds depend on (sweep seed, cell, replicate) only, so the runs of replicates 0..R-1 are
// the same whatever the replicate count; asking a stored sweep of R replicates for R' > R keeps
// its runs and adds the missing ones. Runs are laid out cell-major (run_index = cell x R +
// replicate), so the stored runs move to the ids of the larger layout, in one transaction.
#include <cstdint>
#include <optional>
#include <vector>

#include "store/store.h"
#include "sweep/sweep.h"

namespace sf {

class SqliteDb;

/// The stored sweep that is `spec` with another replicate count (same base configuration,
/// axes and seed), if any.
std::optional<StoredSweep> same_sweep_other_replicates(const std::vector<StoredSweep>& stored,
                                                       const SweepSpec& spec);

/// Inside a write transaction: gives `sweep` (fewer replicates than `spec`) the spec's
/// replicate count. Its runs move to fresh run ids after every sweep's range (run_id =
/// first_run_id + run_index of the larger layout) in every table keyed by run_id; the sweep
/// row takes the record's hash, file, replicates and total. Throws ConfigError if another live
/// process holds claims on the sweep. Returns the updated sweep.
StoredSweep extend_sweep(SqliteDb& db, const StoredSweep& sweep, const SweepRecord& record,
                         std::int64_t cell_count);

/// Throws StoreError if the sweep row no longer has the run-id range `sweep` was joined with
/// (another process extended it meanwhile): a run written now would land on another's id.
void require_same_layout(SqliteDb& db, const StoredSweep& sweep, const std::string& path);

}  // namespace sf
