#pragma once
// Provenance: which build of swarmforage wrote a result. Recorded beside the results (the
// store's meta and builds tables, `swarmforage --version`), never inside them: no simulation
// result depends on it.
#include <string>
#include <string_view>

namespace sf {

struct BuildInfo {
  std::string_view version;     ///< project version, e.g. "0.1.0"
  std::string_view git;         ///< `git describe --always --dirty --tags`, "unknown" outside git
  std::string_view compiler;    ///< e.g. "GNU 12.2.0"
  std::string_view build_type;  ///< CMAKE_BUILD_TYPE, e.g. "Release"
  std::string_view flags;       ///< the C++ compile flags of the build
  bool mpi = false;             ///< built with the MPI runner
};

/// This binary's build.
const BuildInfo& build_info();

/// One line: "swarmforage 0.1.0 (git v0.1-3-gabc, GNU 12.2.0, Release, MPI)".
std::string describe_build(const BuildInfo& build);

}  // namespace sf
