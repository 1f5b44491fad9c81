#pragma once
// A thin RAII layer over the SQLite C API for the result store: a connection and prepared
// statements that throw StoreError (a one-line message naming the database file).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/config.h"

struct sqlite3;
struct sqlite3_stmt;

namespace sf {

/// A result-store problem; what() is one line starting with the database path.
class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& message) : std::runtime_error(error_line(message)) {}
};

class SqliteDb {
 public:
  /// kQueryOnly never writes (PRAGMA query_only) but opens read-write when the file allows,
  /// so that closing the last connection removes the -wal and -shm files as a writer does.
  enum class Mode { kReadOnly, kReadWriteCreate, kQueryOnly };
  /// Opens `path`; throws StoreError if SQLite cannot open it. A file that is not a
  /// database is only detected by the first statement (SQLite opens lazily).
  SqliteDb(const std::string& path, Mode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs one or more statements without results.
  void exec(const std::string& sql);
  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }
  /// "<path>: <what>: <sqlite message>".
  [[noreturn]] void fail(std::string_view what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class SqliteStatement {
 public:
  SqliteStatement(SqliteDb& db, const std::string& sql);
  ~SqliteStatement();
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  /// Parameters are 1-based, as in SQLite.
  void bind(int index, std::int64_t value);
  void bind(int index, double value);
  void bind(int index, std::string_view text);
  void bind(int index, const std::optional<double>& value);
  void bind_null(int index);

  /// Advances; true if a row is available.
  bool step();
  /// Steps a statement that returns no rows, then resets it for reuse.
  void run();
  void reset();

  int column_count() const;
  std::string column_name(int column) const;
  /// SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB or SQLITE_NULL.
  int column_type(int column) const;
  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;

 private:
  void check_bind(int rc);
  SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE on construction; ROLLBACK in the destructor unless commit() ran.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

 private:
  SqliteDb& db_;
  bool open_ = true;
};

/// PRAGMA journal_mode = WAL, retried while another connection holds the lock (two
/// processes opening a new store at once); throws StoreError: "not an SQLite database" only
/// when SQLite says so, else why the mode could not be set.
void set_wal_mode(SqliteDb& db);

/// `name` as a double-quoted SQL identifier ("swarm.algorithm").
std::string sql_identifier(std::string_view name);

}  // namespace sf
