#pragma once
// CSV export of a result store: one file per table (sweeps, runs, milestones, pickups,
// deliveries), RFC 4180 (CRLF line ends; a field with a comma, quote, CR or LF is quoted,
// quotes doubled). NULL is an empty field; reals use the shortest round-trip form.
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "store/store_sqlite.h"

namespace sf {

/// One CSV field, quoted if needed.
std::string csv_field(std::string_view text);

/// Writes `table` (header line, then rows ordered by its key) as CSV, leaving out the
/// named columns.
void write_table_csv(SqliteDb& db, std::string_view table, std::ostream& out,
                     const std::vector<std::string>& omit_columns = {});

/// Opens a store read-only and checks it is one: throws StoreError for a missing file,
/// a file that is not SQLite, or a database without the store's tables.
void check_store_file(const std::string& db_path);

/// The files export_store_csv writes: `dir`/<table>.csv.
std::vector<std::string> export_file_names(const std::string& dir);

/// Exports every table to `dir`/<table>.csv (dir is created), read in one transaction. Checks the
/// store first and writes each file under a temporary name, renamed once all tables are written.
/// Returns the row count of the runs table.
std::int64_t export_store_csv(const std::string& db_path, const std::string& dir);

/// Every table as CSV text, one after the other, without `omit_columns` (for comparing
/// stores, e.g. without the wall_s column).
std::string dump_store(const std::string& db_path, const std::vector<std::string>& omit_columns);

}  // namespace sf
