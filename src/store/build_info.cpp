#include "store/build_info.h"

#include <fmt/format.h>

#include "build_config.h"  // generated at configure time
#include "build_git.h"     // generated at every build

namespace sf {

const BuildInfo& build_info() {
  static const BuildInfo info{SF_BUILD_VERSION, SF_BUILD_GIT,   SF_BUILD_COMPILER,
                              SF_BUILD_TYPE,    SF_BUILD_FLAGS, SF_BUILD_MPI != 0};
  return info;
}

std::string describe_build(const BuildInfo& build) {
  return fmt::format("swarmforage {} (git {}, {}, {}{})", build.version, build.git, build.compiler,
                     build.build_type, build.mpi ? ", MPI" : "");
}

}  // namespace sf
