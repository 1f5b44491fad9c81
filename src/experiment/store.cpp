#include "experiment/store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/hash.h"
#include "experiment/result_json.h"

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
  if (!tables.count("meta") || !tables.count("runs") || !tables.count("sweeps"))
    throw StoreError(
        fmt::format("{}: an SQLite database but not a swarmforage result store "
                    "(no meta/sweeps/runs tables); use a new --db file",
                    db.path()));
  SqliteStatement query(db, "SELECT value FROM meta WHERE key = 'schema_version'");
  const std::string version = query.step() ? query.column_text(0) : "none";
  if (version != std::to_string(kStoreSchemaVersion))
    throw StoreError(fmt::format("{}: store schema version {}, this swarmforage writes version {}",
                                 db.path(), version, kStoreSchemaVersion));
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
  try {
    db.exec("PRAGMA journal_mode = WAL");
  } catch (const StoreError&) {
    throw StoreError(fmt::format("{}: not an SQLite database (or unreadable)", db.path()));
  }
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
      insert_delivery;

  void prepare() {
    if (status) return;
    status.emplace(db, "SELECT status FROM runs WHERE run_id = ?");
    insert_run.emplace(db, insert_run_sql(config_entries(SimConfig{})));
    insert_milestone.emplace(db, "INSERT INTO milestones VALUES (?, ?, ?, ?)");
    insert_pickup.emplace(db, "INSERT INTO pickups VALUES (?, ?, ?)");
    insert_delivery.emplace(db, "INSERT INTO deliveries VALUES (?, ?, ?)");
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
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    const std::string file = path + suffix;
    std::error_code error;
    if (!std::filesystem::exists(file, error) && !error) missing_.push_back(file);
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
  transaction.commit();
  for (auto& sweep : sweeps())
    if (sweep.sweep_id == id) return sweep;
  throw StoreError(fmt::format("{}: the new sweep row vanished", path()));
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
  const auto status = impl_->status_of(run_id);
  if (status == "done") return false;
  if (status) impl_->delete_run(run_id);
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
