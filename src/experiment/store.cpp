#include "experiment/store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/hash.h"
#include "experiment/file_io.h"
#include "experiment/result_json.h"
#include "experiment/store_claims.h"

namespace sf {

namespace {

constexpr std::string_view kCreatedBy = "swarmforage 0.1.0";

constexpr std::string_view kFixedSchema = R"(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sweeps (
  sweep_id INTEGER PRIMARY KEY, name TEXT NOT NULL, file_path TEXT NOT NULL,
  file_text TEXT NOT NULL, sweep_hash TEXT NOT NULL, base_config TEXT NOT NULL,
  axes TEXT NOT NULL, replicates INTEGER NOT NULL, seed INTEGER NOT NULL,
  total_runs INTEGER NOT NULL, first_run_id INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS milestones (
  run_id INTEGER NOT NULL REFERENCES runs(run_id), kind TEXT NOT NULL, fraction REAL NOT NULL,
  time_s REAL, PRIMARY KEY (run_id, kind, fraction));
CREATE TABLE IF NOT EXISTS pickups (run_id INTEGER NOT NULL, idx INTEGER NOT NULL,
  time_s REAL NOT NULL, PRIMARY KEY (run_id, idx));
CREATE TABLE IF NOT EXISTS deliveries (run_id INTEGER NOT NULL, idx INTEGER NOT NULL,
  time_s REAL NOT NULL, PRIMARY KEY (run_id, idx));
CREATE TABLE IF NOT EXISTS claims (
  sweep_id INTEGER NOT NULL, run_index INTEGER NOT NULL, owner TEXT NOT NULL,
  heartbeat_s REAL NOT NULL, PRIMARY KEY (sweep_id, run_index));
)";

constexpr std::string_view kRunColumns =
    "run_id, sweep_id, run_index, cell_index, replicate, seed, config_hash, status, sim_time_s, "
    "collected, picked_up, last_pickup_s, completion_s, wall_s, extras";
constexpr int kRunFixedColumns = 15;

std::string_view sql_type(FieldKind kind) {
  switch (kind) {
    case FieldKind::kReal:
      return "REAL";
    case FieldKind::kInteger:
    case FieldKind::kBoolean:
      return "INTEGER";
    case FieldKind::kChoice:
      return "TEXT";
  }
  return "TEXT";
}

std::string runs_table_sql(const std::vector<ConfigEntry>& entries) {
  std::string sql =
      "CREATE TABLE IF NOT EXISTS runs (\n"
      "  run_id INTEGER PRIMARY KEY, sweep_id INTEGER NOT NULL REFERENCES sweeps(sweep_id),\n"
      "  run_index INTEGER NOT NULL, cell_index INTEGER NOT NULL, replicate INTEGER NOT NULL,\n"
      "  seed INTEGER NOT NULL, config_hash TEXT NOT NULL, status TEXT NOT NULL,\n"
      "  sim_time_s REAL NOT NULL, collected INTEGER NOT NULL, picked_up INTEGER NOT NULL,\n"
      "  last_pickup_s REAL, completion_s REAL, wall_s REAL NOT NULL, extras TEXT NOT NULL";
  for (const auto& e : entries)
    sql += fmt::format(",\n  {} {}", sql_identifier(e.key), sql_type(e.kind));
  return sql + ",\n  UNIQUE (sweep_id, run_index));\n";
}

std::string insert_run_sql(const std::vector<ConfigEntry>& entries) {
  std::string columns(kRunColumns);
  std::string params = "?";
  for (int i = 1; i < kRunFixedColumns; ++i) params += ", ?";
  for (const auto& e : entries) {
    columns += ", " + sql_identifier(e.key);
    params += ", ?";
  }
  return fmt::format("INSERT OR IGNORE INTO runs ({}) VALUES ({})", columns, params);
}

std::set<std::string> table_names(SqliteDb& db) {
  SqliteStatement query(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
  std::set<std::string> names;
  while (query.step()) names.insert(query.column_text(0));
  return names;
}

std::set<std::string> column_names(SqliteDb& db, std::string_view table) {
  SqliteStatement query(db, fmt::format("PRAGMA table_info({})", sql_identifier(table)));
  std::set<std::string> names;
  while (query.step()) names.insert(query.column_text(1));
  return names;
}

void check_existing_store(SqliteDb& db) {
  const auto tables = table_names(db);
  if (tables.empty()) return;
  if (tables.count("evolutions") || tables.count("genomes"))
    throw StoreError(fmt::format(
        "{}: an evolve checkpoint store (written by swarmforage evolve), not a sweep result "
        "store; use another --db file",
        quote_input(db.path())));
  if (!tables.count("meta") || !tables.count("runs") || !tables.count("sweeps"))
    throw StoreError(
        fmt::format("{}: an SQLite database but not a swarmforage result store "
                    "(no meta/sweeps/runs tables); use a new --db file",
                    quote_input(db.path())));
  SqliteStatement query(db, "SELECT value FROM meta WHERE key = 'schema_version'");
  const std::string version = query.step() ? query.column_text(0) : "none";
  if (version != std::to_string(kStoreSchemaVersion))
    throw StoreError(fmt::format("{}: store schema version {}, this swarmforage writes version {}",
                                 quote_input(db.path()), quote_input(version),
                                 kStoreSchemaVersion));
}

/// Creates missing tables, and columns for configuration keys added since the file was made.
void ensure_schema(SqliteDb& db, const std::vector<ConfigEntry>& entries) {
  SqliteTransaction transaction(db);
  db.exec(std::string(kFixedSchema) + runs_table_sql(entries));
  const auto existing = column_names(db, "runs");
  for (const auto& e : entries)
    if (!existing.count(e.key))
      db.exec(fmt::format("ALTER TABLE runs ADD COLUMN {} {}", sql_identifier(e.key),
                          sql_type(e.kind)));
  db.exec(
      fmt::format("INSERT OR IGNORE INTO meta VALUES ('schema_version', '{}'), "
                  "('created_by', '{}')",
                  kStoreSchemaVersion, kCreatedBy));
  transaction.commit();
}

void open_pragmas(SqliteDb& db) {
  set_wal_mode(db);
  db.exec("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON");
}

void bind_entry(SqliteStatement& statement, int index, const ConfigEntry& entry) {
  switch (entry.kind) {
    case FieldKind::kReal:
      statement.bind(index, entry.number);
      break;
    case FieldKind::kInteger:
      statement.bind(index, std::int64_t{std::stoll(entry.text)});
      break;
    case FieldKind::kBoolean:
      statement.bind(index, std::int64_t{entry.number != 0.0});
      break;
    case FieldKind::kChoice:
      statement.bind(index, std::string_view(entry.text));
      break;
  }
}

std::string run_extras(const RunResult& result, std::string_view error) {
  if (error.empty()) return extras_json(result.extras);
  return fmt::format("{{\"error\": {}}}", json_string(error));
}

}  // namespace

struct ResultStore::Impl {
  explicit Impl(const std::string& path) : db(path, SqliteDb::Mode::kReadWriteCreate) {
    check_existing_store(db);  // before WAL: never convert someone else's database
    open_pragmas(db);
    ensure_schema(db, config_entries(SimConfig{}));
  }
  SqliteDb db;
  std::optional<SqliteStatement> status, insert_run, insert_milestone, insert_pickup,
      insert_delivery, drop_claim;
  double last_heartbeat_s = claim_clock_s();

  void prepare() {
    if (status) return;
    status.emplace(db, "SELECT status FROM runs WHERE run_id = ?");
    insert_run.emplace(db, insert_run_sql(config_entries(SimConfig{})));
    insert_milestone.emplace(db, "INSERT INTO milestones VALUES (?, ?, ?, ?)");
    insert_pickup.emplace(db, "INSERT INTO pickups VALUES (?, ?, ?)");
    insert_delivery.emplace(db, "INSERT INTO deliveries VALUES (?, ?, ?)");
    drop_claim.emplace(db, "DELETE FROM claims WHERE sweep_id = ? AND run_index = ?");
  }
  std::optional<std::string> status_of(std::int64_t run_id);
  void delete_run(std::int64_t run_id);
  void write_row(std::int64_t run_id, std::int64_t sweep_id, const SweepRun& run,
                 const RunResult& result, std::string_view error);
  void write_milestones(std::int64_t run_id, std::string_view kind, const Milestones& times);
  void write_times(SqliteStatement& insert, std::int64_t run_id, const std::vector<double>& times);
};

std::optional<std::string> ResultStore::Impl::status_of(std::int64_t run_id) {
  status->bind(1, run_id);
  std::optional<std::string> text;
  if (status->step()) text = status->column_text(0);
  status->reset();
  return text;
}

void ResultStore::Impl::delete_run(std::int64_t run_id) {
  for (const auto* table : {"milestones", "pickups", "deliveries", "runs"})
    db.exec(fmt::format("DELETE FROM {} WHERE run_id = {}", table, run_id));
}

void ResultStore::Impl::write_row(std::int64_t run_id, std::int64_t sweep_id, const SweepRun& run,
                                  const RunResult& result, std::string_view error) {
  SqliteStatement& s = *insert_run;
  s.bind(1, run_id);
  s.bind(2, sweep_id);
  s.bind(3, run.run_index);
  s.bind(4, run.cell_index);
  s.bind(5, run.replicate);
  s.bind(6, run.config.run.seed);
  s.bind(7, std::string_view(hex64(config_hash(run.config))));
  s.bind(8, std::string_view(error.empty() ? "done" : "failed"));
  s.bind(9, result.sim_time_s);
  s.bind(10, result.collected);
  s.bind(11, result.picked_up);
  s.bind(12, result.last_pickup_s);
  s.bind(13, result.completion_s);
  s.bind(14, result.wall_s);
  s.bind(15, std::string_view(run_extras(result, error)));
  int index = kRunFixedColumns + 1;
  for (const auto& entry : config_entries(run.config)) bind_entry(s, index++, entry);
  s.run();
}

void ResultStore::Impl::write_milestones(std::int64_t run_id, std::string_view kind,
                                         const Milestones& times) {
  for (int k = 1; k <= kMilestoneCount; ++k) {
    insert_milestone->bind(1, run_id);
    insert_milestone->bind(2, kind);
    insert_milestone->bind(3, k / 10.0);
    insert_milestone->bind(4, times[k - 1]);
    insert_milestone->run();
  }
}

void ResultStore::Impl::write_times(SqliteStatement& insert, std::int64_t run_id,
                                    const std::vector<double>& times) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    insert.bind(1, run_id);
    insert.bind(2, static_cast<std::int64_t>(i));
    insert.bind(3, times[i]);
    insert.run();
  }
}

NewStoreFiles::NewStoreFiles(const std::string& path) {
  // SQLite follows a symbolic link and puts its side files beside the target.
  const std::string target = resolved_path(path).string();
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    const std::string file = target + suffix;
    std::error_code error;
    const auto status = std::filesystem::symlink_status(file, error);
    if (status.type() == std::filesystem::file_type::not_found) missing_.push_back(file);
  }
}

void NewStoreFiles::remove_created() const {
  std::error_code ignored;
  for (const auto& file : missing_) std::filesystem::remove(file, ignored);
}

ResultStore::ResultStore(const std::string& path) {
  const NewStoreFiles new_files(path);
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const StoreError&) {
    new_files.remove_created();  // a refused --db leaves the directory as it was
    throw;
  }
}
ResultStore::~ResultStore() = default;

const std::string& ResultStore::path() const { return impl_->db.path(); }

std::vector<StoredSweep> ResultStore::sweeps() {
  SqliteStatement query(impl_->db,
                        "SELECT sweep_id, name, sweep_hash, total_runs, first_run_id FROM sweeps "
                        "ORDER BY sweep_id");
  std::vector<StoredSweep> out;
  while (query.step())
    out.push_back({query.column_int64(0), query.column_text(1), query.column_text(2),
                   query.column_int64(3), query.column_int64(4)});
  return out;
}

StoredSweep ResultStore::add_sweep(const SweepRecord& r) {
  SqliteTransaction transaction(impl_->db);
  const StoredSweep added = insert_sweep(r);
  transaction.commit();
  return added;
}

StoredSweep ResultStore::insert_sweep(const SweepRecord& r) {
  SqliteStatement insert(impl_->db,
                         "INSERT INTO sweeps (name, file_path, file_text, sweep_hash, base_config, "
                         "axes, replicates, seed, total_runs, first_run_id) VALUES (?, ?, ?, ?, ?, "
                         "?, ?, ?, ?, (SELECT COALESCE(MAX(first_run_id + total_runs), 1) FROM "
                         "sweeps))");
  const std::string_view texts[] = {r.name,       r.file_path,   r.file_text,
                                    r.sweep_hash, r.base_config, r.axes};
  for (int i = 0; i < 6; ++i) insert.bind(i + 1, texts[i]);
  insert.bind(7, r.replicates);
  insert.bind(8, r.seed);
  insert.bind(9, r.total_runs);
  insert.run();
  const std::int64_t id = sqlite3_last_insert_rowid(impl_->db.handle());
  for (auto& sweep : sweeps())
    if (sweep.sweep_id == id) return sweep;
  throw StoreError(fmt::format("{}: the new sweep row vanished", quote_input(path())));
}

StoredSweep ResultStore::join_or_add_sweep(const SweepRecord& record, bool force_new) {
  SqliteTransaction transaction(impl_->db);  // BEGIN IMMEDIATE: one writer looks and adds
  const auto stored = sweeps();
  std::vector<StoredSweep> same;
  for (const auto& sweep : stored)
    if (sweep.sweep_hash == record.sweep_hash) same.push_back(sweep);
  if (same.size() > 1)
    throw StoreError(fmt::format(
        "{}: damaged store: sweep '{}' (hash {}) is stored {} times (ids {} and {}; two sweeps "
        "started at once by an older swarmforage); keep one of them, or use another --db",
        quote_input(path()), quote_input(record.name), record.sweep_hash, same.size(),
        same[0].sweep_id, same[1].sweep_id));
  if (same.size() == 1) return same.front();
  if (!stored.empty() && !force_new) {
    const auto& last = stored.back();
    const std::string others =
        stored.size() > 1 ? fmt::format(" and {} other sweep(s)", stored.size() - 1) : "";
    throw ConfigError(fmt::format(
        "{}: holds sweep '{}' (hash {}){}, not this sweep '{}' (hash {}); use --force-new-sweep "
        "to add it to this store, or another --db file",
        quote_input(path()), quote_input(last.name), quote_input(last.sweep_hash), others,
        quote_input(record.name), record.sweep_hash));
  }
  const StoredSweep added = insert_sweep(record);
  transaction.commit();
  return added;
}

void ResultStore::check_sweep(const StoredSweep& sweep, const SweepSpec& spec) {
  SqliteDb& db = impl_->db;
  auto damaged = [&](const std::string& what) {
    return StoreError(fmt::format(
        "{}: damaged store: sweep '{}' (id {}): {}; repair the store or use another --db",
        quote_input(path()), quote_input(sweep.name), sweep.sweep_id, what));
  };
  // Every sweep row: typed columns and disjoint run-id ranges [first, first + total).
  SqliteStatement rows(db,
                       "SELECT sweep_id, typeof(total_runs), typeof(first_run_id), total_runs, "
                       "first_run_id FROM sweeps ORDER BY first_run_id, sweep_id");
  std::int64_t previous_end = 1, previous_id = 0;
  while (rows.step()) {
    const std::int64_t id = rows.column_int64(0);
    if (rows.column_text(1) != "integer" || rows.column_text(2) != "integer")
      throw damaged(
          fmt::format("sweep id {} has a total_runs or first_run_id that is not an "
                      "integer",
                      id));
    const std::int64_t total = rows.column_int64(3), first = rows.column_int64(4);
    if (total < 1 || total > kMaxSweepRuns || first < 1 || first > (std::int64_t{1} << 60))
      throw damaged(fmt::format("sweep id {} claims {} runs from run id {}", id, total, first));
    if (first < previous_end)
      throw damaged(fmt::format("the run ids of sweeps {} and {} overlap", previous_id, id));
    previous_end = first + total;
    previous_id = id;
  }
  if (sweep.total_runs != spec.run_count())
    throw damaged(fmt::format("total_runs is {}, the sweep file makes {} runs", sweep.total_runs,
                              spec.run_count()));
  // Every run row of the sweep: where it sits in the matrix, its status and seed.
  SqliteStatement runs(db,
                       "SELECT run_id, typeof(run_index), run_index, cell_index, replicate, seed, "
                       "status FROM runs WHERE sweep_id = ?");
  runs.bind(1, sweep.sweep_id);
  while (runs.step()) {
    const std::int64_t run_id = runs.column_int64(0), index = runs.column_int64(2);
    if (runs.column_text(1) != "integer" || index < 0 || index >= sweep.total_runs ||
        run_id != sweep.first_run_id + index)
      throw damaged(fmt::format("run id {} has run_index {} (expected run_id - first_run_id = {})",
                                run_id, quote_input(runs.column_text(2)),
                                run_id - sweep.first_run_id));
    const std::string status = runs.column_text(6);
    if (status != "done" && status != "failed")
      throw damaged(fmt::format("run {} has status '{}' (expected 'done' or 'failed')", index,
                                quote_input(status)));
    const std::int64_t cell = index / spec.replicates, replicate = index % spec.replicates;
    if (runs.column_int64(3) != cell || runs.column_int64(4) != replicate)
      throw damaged(fmt::format("run {} is stored as cell {}, replicate {} (expected {}, {})",
                                index, runs.column_int64(3), runs.column_int64(4), cell,
                                replicate));
    if (runs.column_int64(5) != run_seed(spec, cell, replicate))
      throw damaged(fmt::format("run {} has seed {}, the sweep derives {}", index,
                                runs.column_int64(5), run_seed(spec, cell, replicate)));
  }
  SqliteStatement strays(db,
                         "SELECT run_id, sweep_id FROM runs WHERE run_id >= ? AND run_id < ? AND "
                         "sweep_id != ? LIMIT 1");
  strays.bind(1, sweep.first_run_id);
  strays.bind(2, sweep.first_run_id + sweep.total_runs);
  strays.bind(3, sweep.sweep_id);
  if (strays.step())
    throw damaged(fmt::format("run id {} in its range belongs to sweep id {}",
                              strays.column_int64(0), strays.column_int64(1)));
}

std::vector<std::int64_t> ResultStore::claim_runs(const StoredSweep& sweep,
                                                  std::deque<std::int64_t>& candidates,
                                                  std::size_t want, bool skip_failed,
                                                  std::vector<std::int64_t>& busy,
                                                  std::string& busy_owner) {
  std::vector<std::int64_t> claimed;
  if (candidates.empty() || want == 0) return claimed;
  SqliteDb& db = impl_->db;
  SqliteTransaction transaction(db);
  SqliteStatement status(db, "SELECT status FROM runs WHERE run_id = ?");
  SqliteStatement claim(db,
                        "SELECT owner, heartbeat_s FROM claims WHERE sweep_id = ? AND "
                        "run_index = ?");
  SqliteStatement insert(db, "INSERT OR REPLACE INTO claims VALUES (?, ?, ?, ?)");
  const double now = claim_clock_s();
  while (!candidates.empty() && claimed.size() < want) {
    const std::int64_t index = candidates.front();
    candidates.pop_front();
    status.bind(1, sweep.first_run_id + index);
    const std::string state = status.step() ? status.column_text(0) : "";
    status.reset();
    if (state == "done" || (skip_failed && state == "failed")) continue;
    claim.bind(1, sweep.sweep_id);
    claim.bind(2, index);
    if (claim.step()) {
      const std::string owner = claim.column_text(0);
      const bool taken =
          owner != claim_owner() && claim_owner_alive(owner, claim.column_double(1), now);
      claim.reset();
      if (taken) {
        busy.push_back(index);
        busy_owner = owner;
        continue;
      }
    } else {
      claim.reset();
    }
    insert.bind(1, sweep.sweep_id);
    insert.bind(2, index);
    insert.bind(3, std::string_view(claim_owner()));
    insert.bind(4, now);
    insert.run();
    claimed.push_back(index);
  }
  transaction.commit();
  return claimed;
}

void ResultStore::heartbeat_claims() {
  const double now = claim_clock_s();
  if (now - impl_->last_heartbeat_s < kClaimHeartbeat_s) return;
  impl_->last_heartbeat_s = now;
  SqliteStatement update(impl_->db, "UPDATE claims SET heartbeat_s = ? WHERE owner = ?");
  update.bind(1, now);
  update.bind(2, std::string_view(claim_owner()));
  update.run();
}

void ResultStore::release_claims() {
  SqliteStatement drop(impl_->db, "DELETE FROM claims WHERE owner = ?");
  drop.bind(1, std::string_view(claim_owner()));
  drop.run();
}

std::int64_t ResultStore::done_count(std::int64_t sweep_id) {
  SqliteStatement query(impl_->db,
                        "SELECT COUNT(*) FROM runs WHERE sweep_id = ? AND status = 'done'");
  query.bind(1, sweep_id);
  query.step();
  return query.column_int64(0);
}

std::vector<std::int64_t> ResultStore::done_runs(std::int64_t sweep_id) {
  SqliteStatement query(impl_->db,
                        "SELECT run_index FROM runs WHERE sweep_id = ? AND status = 'done' "
                        "ORDER BY run_index");
  query.bind(1, sweep_id);
  std::vector<std::int64_t> out;
  while (query.step()) out.push_back(query.column_int64(0));
  return out;
}

bool ResultStore::write_run(const StoredSweep& sweep, const SweepRun& run, const RunResult& result,
                            std::string_view error) {
  impl_->prepare();
  const std::int64_t run_id = sweep.first_run_id + run.run_index;
  SqliteTransaction transaction(impl_->db);
  impl_->drop_claim->bind(1, sweep.sweep_id);
  impl_->drop_claim->bind(2, run.run_index);
  impl_->drop_claim->run();
  const auto status = impl_->status_of(run_id);
  if (status == "done") {  // another process on this store stored it first
    transaction.commit();
    return false;
  }
  impl_->delete_run(run_id);  // a failed attempt, or rows a damaged store left behind
  impl_->write_row(run_id, sweep.sweep_id, run, result, error);
  if (!error.empty()) {  // a failed run has no events worth storing
    transaction.commit();
    return true;
  }
  impl_->write_milestones(run_id, "pickup", result.pickup_milestones_s);
  impl_->write_milestones(run_id, "delivery", result.delivery_milestones_s);
  impl_->write_times(*impl_->insert_pickup, run_id, result.pickup_times_s());
  impl_->write_times(*impl_->insert_delivery, run_id, result.delivery_times_s());
  transaction.commit();
  return true;
}

SweepRecord make_sweep_record(const SweepSpec& spec) {
  return {
      spec.name,       spec.file_path,  spec.file_text, sweep_hash(spec), config_to_toml(spec.base),
      axes_json(spec), spec.replicates, spec.seed,      spec.run_count()};
}

bool has_sqlite_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[16] = {};
  return in.read(header, sizeof header) &&
         std::string_view(header, 16) == std::string_view("SQLite format 3\0", 16);
}

}  // namespace sf
