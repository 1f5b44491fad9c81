#include "store/store_schema.h"

#include <fmt/format.h>

#include "config/file_io.h"
#include "sim/timeseries.h"
#include "store/store.h"
#include "store/store_builds.h"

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

std::string_view sql_type(FieldKind kind) {
  switch (kind) {
    case FieldKind::kReal:
      return "REAL";
    case FieldKind::kInteger:
    case FieldKind::kBoolean:
      return "INTEGER";
    case FieldKind::kChoice:
    case FieldKind::kText:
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

constexpr std::string_view kTimeSeriesColumns =
    "run_id, time_s, picked_up, collected, carrying, pheromones, clusters, repulsive_points, "
    "cells_visited";

/// One row per run and sample; robots_<state> columns for every algorithm's states (NULL for
/// the states the run's algorithm does not have). WITHOUT ROWID: the key is the only index.
std::string timeseries_table_sql() {
  std::string sql =
      "CREATE TABLE IF NOT EXISTS timeseries (\n"
      "  run_id INTEGER NOT NULL, time_s REAL NOT NULL, picked_up INTEGER NOT NULL,\n"
      "  collected INTEGER NOT NULL, carrying INTEGER NOT NULL, pheromones INTEGER NOT NULL,\n"
      "  clusters INTEGER NOT NULL, repulsive_points INTEGER NOT NULL,\n"
      "  cells_visited INTEGER NOT NULL";
  for (const auto& state : all_state_columns())
    sql += fmt::format(",\n  {} INTEGER", sql_identifier("robots_" + state));
  return sql + ",\n  PRIMARY KEY (run_id, time_s)) WITHOUT ROWID;\n";
}

}  // namespace

std::string insert_timeseries_sql() {
  std::string columns(kTimeSeriesColumns);
  std::string params = "?";
  for (int i = 1; i < kTimeSeriesFixedColumns; ++i) params += ", ?";
  for (const auto& state : all_state_columns()) {
    columns += ", " + sql_identifier("robots_" + state);
    params += ", ?";
  }
  return fmt::format("INSERT INTO timeseries ({}) VALUES ({})", columns, params);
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

namespace {

std::set<std::string> column_names(SqliteDb& db, std::string_view table) {
  SqliteStatement query(db, fmt::format("PRAGMA table_info({})", sql_identifier(table)));
  std::set<std::string> names;
  while (query.step()) names.insert(query.column_text(1));
  return names;
}

}  // namespace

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
  if (version != std::to_string(kStoreSchemaVersion) && version != "1")  // 1: upgraded
    throw StoreError(fmt::format("{}: store schema version {}, this swarmforage writes version {}",
                                 quote_input(db.path()), quote_input(version),
                                 kStoreSchemaVersion));
}

void ensure_schema(SqliteDb& db, const std::vector<ConfigEntry>& entries) {
  SqliteTransaction transaction(db);
  db.exec(std::string(kFixedSchema) + std::string(kBuildsSchema) + runs_table_sql(entries) +
          timeseries_table_sql());
  const auto existing = column_names(db, "runs");
  for (const auto& e : entries)
    if (!existing.count(e.key))
      db.exec(fmt::format("ALTER TABLE runs ADD COLUMN {} {}", sql_identifier(e.key),
                          sql_type(e.kind)));
  const auto series_columns = column_names(db, "timeseries");
  for (const auto& state : all_state_columns())
    if (!series_columns.count("robots_" + state))
      db.exec(fmt::format("ALTER TABLE timeseries ADD COLUMN {} INTEGER",
                          sql_identifier("robots_" + state)));
  db.exec(
      fmt::format("INSERT OR IGNORE INTO meta VALUES ('schema_version', '{}'), "
                  "('created_by', '{}')",
                  kStoreSchemaVersion, kCreatedBy));
  // A version-1 store differs only by the timeseries table, created above.
  db.exec(fmt::format("UPDATE meta SET value = '{}' WHERE key = 'schema_version' AND value = '1'",
                      kStoreSchemaVersion));
  write_build_meta(db);
  transaction.commit();
}

void open_pragmas(SqliteDb& db) {
  set_wal_mode(db);
  db.exec("PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON");
}

}  // namespace sf
