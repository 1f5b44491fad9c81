#pragma once
// `swarmforage export STORE --csv DIR`: one CSV file per table of a result store.
#include <string>

namespace sf {

struct ExportOptions {
  std::string db;       ///< result store to read (never modified)
  std::string csv_dir;  ///< output directory, created if missing
};

/// Exit status: 0 written, 2 bad input (missing file, not SQLite, not a store, no --csv;
/// nothing written), 1 a write failed.
int run_export_command(const ExportOptions& options);

}  // namespace sf
