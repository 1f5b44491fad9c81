#pragma once
// The result store's SQLite schema (docs/store-schema.md): the tables, their creation and
// upgrade, the insert statements, and the checks that a file is a store this build can write.
#include <set>
#include <string>
#include <vector>

#include "config/config.h"
#include "store/store_sqlite.h"

namespace sf {

/// Columns of runs before the configuration keys, and of timeseries before the robots_<state>
/// columns: the first parameter index of those is one more.
inline constexpr int kRunFixedColumns = 15;
inline constexpr int kTimeSeriesFixedColumns = 9;

std::string insert_run_sql(const std::vector<ConfigEntry>& entries);
std::string insert_timeseries_sql();
std::set<std::string> table_names(SqliteDb& db);
/// Throws StoreError unless the file is empty or a result store of a schema this build writes.
void check_existing_store(SqliteDb& db);
/// Creates missing tables, and columns for configuration keys added since the file was made.
void ensure_schema(SqliteDb& db, const std::vector<ConfigEntry>& entries);
void open_pragmas(SqliteDb& db);

}  // namespace sf
