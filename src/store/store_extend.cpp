#include "store/store_extend.h"

#include <fmt/format.h>

#include <string>

#include "config/config.h"
#include "config/file_io.h"
#include "store/store_claims.h"
#include "store/store_sqlite.h"

namespace sf {

namespace {

/// Tables with a run_id column (runs, milestones, pickups, ...; whatever the schema holds).
std::vector<std::string> run_id_tables(SqliteDb& db) {
  std::vector<std::string> names;
  SqliteStatement tables(db,
                         "SELECT name FROM sqlite_master WHERE type = 'table' AND name IN "
                         "(SELECT m.name FROM sqlite_master m, pragma_table_info(m.name) c "
                         "WHERE m.type = 'table' AND c.name = 'run_id') ORDER BY name");
  while (tables.step()) names.push_back(tables.column_text(0));
  return names;
}

void refuse_live_claims(SqliteDb& db, const StoredSweep& sweep, const std::string& path) {
  SqliteStatement claims(db, "SELECT owner, heartbeat_s FROM claims WHERE sweep_id = ?");
  claims.bind(1, sweep.sweep_id);
  const double now = claim_clock_s();
  while (claims.step()) {
    const std::string owner = claims.column_text(0);
    if (owner != claim_owner() && claim_owner_alive(owner, claims.column_double(1), now))
      throw ConfigError(fmt::format(
          "{}: sweep '{}' is being run by {}; extend it to more replicates once that has "
          "finished",
          quote_input(path), quote_input(sweep.name), describe_claim_owner(owner)));
  }
}

std::int64_t next_free_run_id(SqliteDb& db) {
  SqliteStatement query(db, "SELECT COALESCE(MAX(first_run_id + total_runs), 1) FROM sweeps");
  query.step();
  return query.column_int64(0);
}

}  // namespace

std::optional<StoredSweep> same_sweep_other_replicates(const std::vector<StoredSweep>& stored,
                                                       const SweepSpec& spec) {
  for (const StoredSweep& sweep : stored) {
    if (sweep.replicates == spec.replicates || sweep.replicates < 1) continue;
    SweepSpec other = spec;
    other.replicates = sweep.replicates;
    if (sweep_hash(other) == sweep.sweep_hash) return sweep;
  }
  return std::nullopt;
}

StoredSweep extend_sweep(SqliteDb& db, const StoredSweep& sweep, const SweepRecord& record,
                         std::int64_t cell_count) {
  refuse_live_claims(db, sweep, db.path());
  const std::int64_t old_first = sweep.first_run_id, old_total = sweep.total_runs;
  const std::int64_t old_r = sweep.replicates, new_r = record.replicates;
  const std::int64_t new_first = next_free_run_id(db);  // >= old_first + old_total: no overlap
  // Rows move between tables in one statement each; the foreign keys (milestones -> runs)
  // hold again at commit.
  db.exec("PRAGMA defer_foreign_keys = ON");
  for (const std::string& table : run_id_tables(db)) {
    SqliteStatement move(db, fmt::format("UPDATE {} SET run_id = ?1 + ((run_id - ?2) / ?3) * ?4 + "
                                         "((run_id - ?2) % ?3) WHERE run_id >= ?2 AND run_id < ?5",
                                         table));
    move.bind(1, new_first);
    move.bind(2, old_first);
    move.bind(3, old_r);
    move.bind(4, new_r);
    move.bind(5, old_first + old_total);
    move.run();
  }
  // UNIQUE (sweep_id, run_index) is checked row by row: park the indices out of the way first.
  SqliteStatement park(db, "UPDATE runs SET run_index = -1 - run_index WHERE sweep_id = ?");
  park.bind(1, sweep.sweep_id);
  park.run();
  SqliteStatement reindex(db, "UPDATE runs SET run_index = run_id - ? WHERE sweep_id = ?");
  reindex.bind(1, new_first);
  reindex.bind(2, sweep.sweep_id);
  reindex.run();
  SqliteStatement drop_claims(db, "DELETE FROM claims WHERE sweep_id = ?");
  drop_claims.bind(1, sweep.sweep_id);
  drop_claims.run();
  SqliteStatement update(db,
                         "UPDATE sweeps SET sweep_hash = ?, file_path = ?, file_text = ?, "
                         "replicates = ?, total_runs = ?, first_run_id = ? WHERE sweep_id = ?");
  update.bind(1, std::string_view(record.sweep_hash));
  update.bind(2, std::string_view(record.file_path));
  update.bind(3, std::string_view(record.file_text));
  update.bind(4, new_r);
  update.bind(5, cell_count * new_r);
  update.bind(6, new_first);
  update.bind(7, sweep.sweep_id);
  update.run();
  StoredSweep extended = sweep;
  extended.sweep_hash = record.sweep_hash;
  extended.replicates = new_r;
  extended.total_runs = cell_count * new_r;
  extended.first_run_id = new_first;
  return extended;
}

void require_same_layout(SqliteDb& db, const StoredSweep& sweep, const std::string& path) {
  SqliteStatement query(db, "SELECT first_run_id, total_runs FROM sweeps WHERE sweep_id = ?");
  query.bind(1, sweep.sweep_id);
  if (!query.step() || query.column_int64(0) != sweep.first_run_id ||
      query.column_int64(1) != sweep.total_runs)
    throw StoreError(fmt::format(
        "{}: sweep '{}' was extended to more replicates by another process while this one ran; "
        "run the sweep again to continue it",
        quote_input(path), quote_input(sweep.name)));
}

}  // namespace sf
