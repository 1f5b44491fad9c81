#include "store/store_sqlite.h"

#include <fmt/format.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace sf {

namespace {
constexpr int kBusyTimeout_ms = 10'000;
}

SqliteDb::SqliteDb(const std::string& path, Mode mode) : path_(path) {
  int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (mode == Mode::kReadOnly) flags = SQLITE_OPEN_READONLY;
  if (mode == Mode::kQueryOnly)
    flags = access(path.c_str(), W_OK) == 0 ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("{}: cannot open the database: {}", quote_input(path), message));
  }
  sqlite3_busy_timeout(db_, kBusyTimeout_ms);
  if (mode == Mode::kQueryOnly) exec("PRAGMA query_only = 1");
}

SqliteDb::~SqliteDb() { sqlite3_close_v2(db_); }

void SqliteDb::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw StoreError(fmt::format("{}: {}", quote_input(path_), text));
  }
}

void SqliteDb::fail(std::string_view what) const {
  throw StoreError(fmt::format("{}: {}: {}", quote_input(path_), what, sqlite3_errmsg(db_)));
}

SqliteStatement::SqliteStatement(SqliteDb& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
      SQLITE_OK)
    db.fail("cannot prepare a statement");
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::check_bind(int rc) {
  if (rc != SQLITE_OK) db_.fail("cannot bind a value");
}
void SqliteStatement::bind(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(stmt_, index, value));
}
void SqliteStatement::bind(int index, double value) {
  check_bind(sqlite3_bind_double(stmt_, index, value));
}
void SqliteStatement::bind(int index, std::string_view text) {
  check_bind(sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()),
                               SQLITE_TRANSIENT));
}
void SqliteStatement::bind(int index, const std::optional<double>& value) {
  if (value)
    bind(index, *value);
  else
    bind_null(index);
}
void SqliteStatement::bind_null(int index) { check_bind(sqlite3_bind_null(stmt_, index)); }

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(stmt_);
  db_.fail("query failed");
}

void SqliteStatement::run() {
  while (step()) {
  }
  reset();
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

int SqliteStatement::column_count() const { return sqlite3_column_count(stmt_); }
std::string SqliteStatement::column_name(int column) const {
  return sqlite3_column_name(stmt_, column);
}
int SqliteStatement::column_type(int column) const { return sqlite3_column_type(stmt_, column); }
std::int64_t SqliteStatement::column_int64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}
double SqliteStatement::column_double(int column) const {
  return sqlite3_column_double(stmt_, column);
}
std::string SqliteStatement::column_text(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  const int bytes = sqlite3_column_bytes(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<size_t>(bytes))
              : std::string();
}

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (open_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void SqliteTransaction::commit() {
  db_.exec("COMMIT");
  open_ = false;
}

void set_wal_mode(SqliteDb& db) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kBusyTimeout_ms);
  for (;;) {
    sqlite3_stmt* statement = nullptr;
    int rc = sqlite3_prepare_v2(db.handle(), "PRAGMA journal_mode = WAL", -1, &statement, nullptr);
    std::string mode;
    if (rc == SQLITE_OK) {
      rc = sqlite3_step(statement);
      if (rc == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(statement, 0);
        mode = text ? reinterpret_cast<const char*>(text) : "";
      }
    }
    const std::string message = sqlite3_errmsg(db.handle());
    sqlite3_finalize(statement);
    if (rc == SQLITE_ROW && mode == "wal") return;
    const int primary = rc & 0xff;
    if (primary == SQLITE_NOTADB)
      throw StoreError(
          fmt::format("{}: not an SQLite database (or unreadable)", quote_input(db.path())));
    const bool retry = primary == SQLITE_BUSY || primary == SQLITE_LOCKED || rc == SQLITE_ROW;
    if (!retry || std::chrono::steady_clock::now() > deadline)
      throw StoreError(fmt::format(
          "{}: cannot switch the store to WAL mode: {}", quote_input(db.path()),
          rc == SQLITE_ROW ? fmt::format("it stays in journal mode '{}'", mode) : message));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::string sql_identifier(std::string_view name) {
  std::string out = "\"";
  for (const char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace sf
