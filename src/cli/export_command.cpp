#include "cli/export_command.h"

#include <fmt/format.h>

#include <filesystem>

#include "config/file_io.h"
#include "store/export.h"
#include "store/store.h"

namespace sf {

int run_export_command(const ExportOptions& options) {
  if (options.csv_dir.empty()) {
    fmt::print(stderr, "export: --csv DIR is required (the directory for the CSV files)\n");
    return 2;
  }
  const NewStoreFiles new_files(options.db);
  try {
    check_output_dir("--csv", options.csv_dir);
    std::vector<NamedPath> outputs = {{"--csv", options.csv_dir}};
    for (const auto& name : export_file_names(options.csv_dir)) outputs.push_back({"--csv", name});
    check_distinct_paths({}, {{"the store", options.db}}, outputs);
    check_store_file(options.db);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  } catch (const StoreError& e) {
    new_files.remove_created();  // side files SQLite made while reading a bad file
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  }
  try {
    const std::int64_t runs = export_store_csv(options.db, options.csv_dir);
    std::string tables;
    for (const auto& table : kStoreTables)
      tables += fmt::format("{}{}.csv", tables.empty() ? "" : ", ", table.name);
    fmt::print("{}: exported {} ({} runs) to {}\n", quote_input(options.db), tables, runs,
               quote_input(options.csv_dir));
    return 0;
  } catch (const std::exception& e) {  // StoreError or std::filesystem::filesystem_error
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
}

}  // namespace sf
