#pragma once
// `swarmforage import-argos FILE.argos > experiment.toml`: a CPFA-ARGoS or ARPC-authors XML
// experiment file as a swarmforage experiment file (docs/import-argos.md).
#include <string>

namespace sf {

struct ImportArgosOptions {
  std::string file;  ///< the ARGoS experiment file (XML)
};

/// Prints the TOML on stdout and one "import-argos: not mapped: ..." line per attribute or
/// element it could not map on stderr. Exit status: 0 imported, 2 bad input (one line on
/// stderr, nothing on stdout).
int run_import_argos_command(const ImportArgosOptions& options);

}  // namespace sf
