#include "store/export.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "config/config.h"
#include "config/file_io.h"
#include "store/store.h"

namespace sf {

namespace {

namespace fs = std::filesystem;

std::string cell_text(const SqliteStatement& row, int column) {
  switch (row.column_type(column)) {
    case SQLITE_NULL:
      return "";
    case SQLITE_INTEGER:
      return std::to_string(row.column_int64(column));
    case SQLITE_FLOAT:
      return format_real(row.column_double(column));
    default:
      return csv_field(row.column_text(column));
  }
}

std::vector<std::string> present_tables(SqliteDb& db) {
  SqliteStatement query(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
  std::vector<std::string> names;
  while (query.step()) names.push_back(query.column_text(0));
  return names;
}

/// False for an optional table a store does not have (a version-1 store: no time series).
bool exported(const StoreTable& table, const std::vector<std::string>& present) {
  return !table.optional || std::find(present.begin(), present.end(), table.name) != present.end();
}

void check_tables(SqliteDb& db) {
  SqliteStatement query(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
  std::vector<std::string> names;
  try {
    while (query.step()) names.push_back(query.column_text(0));
  } catch (const StoreError&) {
    throw StoreError(
        fmt::format("{}: not an SQLite database (or unreadable)", quote_input(db.path())));
  }
  if (std::find(names.begin(), names.end(), "evolutions") != names.end())
    throw StoreError(fmt::format(
        "{}: an evolve checkpoint store (written by swarmforage evolve), not a sweep result "
        "store; export reads result stores",
        quote_input(db.path())));
  for (const auto& table : kStoreTables)
    if (!table.optional && std::find(names.begin(), names.end(), table.name) == names.end())
      throw StoreError(fmt::format("{}: not a swarmforage result store (no {} table)",
                                   quote_input(db.path()), table.name));
}

SqliteDb open_store_read_only(const std::string& db_path) {
  std::error_code error;
  const auto status = fs::status(db_path, error);
  if (status.type() == fs::file_type::not_found)
    throw StoreError(fmt::format("{}: no such store file", quote_input(db_path)));
  if (!fs::is_regular_file(status))
    throw StoreError(
        fmt::format("{}: not a regular file; a store is an SQLite file", quote_input(db_path)));
  if (!has_sqlite_header(db_path))
    throw StoreError(fmt::format("{}: not an SQLite database", quote_input(db_path)));
  return SqliteDb(db_path, SqliteDb::Mode::kQueryOnly);
}

std::string_view order_of(std::string_view table) {
  for (const auto& t : kStoreTables)
    if (t.name == table) return t.order_by;
  return "rowid";
}

void prepare_directory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (!fs::is_directory(dir))
    throw StoreError(fmt::format("{}: cannot create the CSV directory{}", quote_input(dir),
                                 error ? ": " + error.message() : ""));
}

/// One read transaction: every table comes from the same snapshot of the store, even while
/// a sweep is writing to it (WAL readers see the last commit before their first read).
class ReadSnapshot {
 public:
  explicit ReadSnapshot(SqliteDb& db) : db_(db) { db_.exec("BEGIN"); }
  ~ReadSnapshot() { sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr); }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  SqliteDb& db_;
};

}  // namespace

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_table_csv(SqliteDb& db, std::string_view table, std::ostream& out,
                     const std::vector<std::string>& omit_columns) {
  SqliteStatement rows(
      db, fmt::format("SELECT * FROM {} ORDER BY {}", sql_identifier(table), order_of(table)));
  std::vector<int> columns;
  for (int c = 0; c < rows.column_count(); ++c)
    if (std::find(omit_columns.begin(), omit_columns.end(), rows.column_name(c)) ==
        omit_columns.end())
      columns.push_back(c);
  for (std::size_t i = 0; i < columns.size(); ++i)
    out << (i ? "," : "") << csv_field(rows.column_name(columns[i]));
  out << "\r\n";
  while (rows.step()) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      out << (i ? "," : "") << cell_text(rows, columns[i]);
    out << "\r\n";
  }
}

void check_store_file(const std::string& db_path) {
  SqliteDb db = open_store_read_only(db_path);
  check_tables(db);
}

std::vector<std::string> export_file_names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& table : kStoreTables)
    names.push_back((fs::path(dir) / fmt::format("{}.csv", table.name)).string());
  return names;
}

std::int64_t export_store_csv(const std::string& db_path, const std::string& dir) {
  SqliteDb db = open_store_read_only(db_path);
  ReadSnapshot snapshot(db);
  check_tables(db);
  prepare_directory(dir);
  // Each file under a temporary name beside it (written through a symbolic link), renamed
  // into place once every table is written; an error removes the temporary files.
  const std::vector<std::string> names = export_file_names(dir);
  const std::vector<std::string> present = present_tables(db);
  std::vector<std::unique_ptr<OutputFile>> files;
  for (std::size_t t = 0; t < names.size(); ++t) {
    if (!exported(kStoreTables[t], present)) continue;
    files.push_back(std::make_unique<OutputFile>(names[t]));
    write_table_csv(db, kStoreTables[t].name, files.back()->stream());
    if (!files.back()->stream())
      throw StoreError(fmt::format("{}: cannot write (disk full?)", quote_input(names[t])));
  }
  for (auto& file : files) file->commit();
  SqliteStatement count(db, "SELECT COUNT(*) FROM runs");
  count.step();
  return count.column_int64(0);
}

std::string dump_store(const std::string& db_path, const std::vector<std::string>& omit_columns) {
  SqliteDb db = open_store_read_only(db_path);
  ReadSnapshot snapshot(db);
  check_tables(db);
  std::ostringstream out;
  const std::vector<std::string> present = present_tables(db);
  for (const auto& table : kStoreTables) {
    if (!exported(table, present)) continue;
    out << "== " << table.name << "\r\n";
    write_table_csv(db, table.name, out, omit_columns);
  }
  return out.str();
}

}  // namespace sf
