#include "cli/import_argos_command.h"

#include <fmt/format.h>

#include <cstdio>

#include "argos_import/argos_import.h"
#include "config/config.h"

namespace sf {

int run_import_argos_command(const ImportArgosOptions& options) {
  ArgosImport imported;
  std::string toml;
  try {
    imported = import_argos_file(options.file);
    toml = imported_toml(imported);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  }
  for (const auto& line : imported.unmapped)
    fmt::print(stderr, "import-argos: not mapped: {}\n", line);
  std::fflush(stderr);
  fmt::print("{}", toml);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace sf
