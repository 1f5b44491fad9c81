#pragma once
// Helpers shared by the store and sweep tests: a scratch directory and direct SQL reads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "store/store_sqlite.h"

namespace sf::testing_support {

/// A fresh directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (auto& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    path_ =
        std::filesystem::temp_directory_path() / ("sf_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The first column of the first row of `sql` as text ("" if no row; "NULL" for NULL).
inline std::string query_text(const std::string& db_path, const std::string& sql) {
  SqliteDb db(db_path, SqliteDb::Mode::kReadOnly);
  SqliteStatement statement(db, sql);
  if (!statement.step()) return "";
  return statement.column_type(0) == 5 /* SQLITE_NULL */ ? "NULL" : statement.column_text(0);
}

inline std::int64_t query_int(const std::string& db_path, const std::string& sql) {
  return std::stoll(query_text(db_path, sql));
}

}  // namespace sf::testing_support
