// A swarmforage built without Open MPI (SF_MPI=OFF, or AUTO without it): a command started by
// an MPI launcher says so and exits 2 instead of running every rank as a whole sweep.
#if !SF_HAVE_MPI
#include <fmt/format.h>

#include "cluster/mpi_farm.h"

namespace sf {

int run_mpi_job(int /*threads*/, const RoundFactory& /*factory*/,
                const std::function<int(TaskRunner*)>& /*rank0*/) {
  fmt::print(stderr,
             "swarmforage: started by an MPI launcher ({}), but this swarmforage was built "
             "without MPI (SF_MPI); install libopenmpi-dev and rebuild, or run without the "
             "launcher\n",
             detect_mpi_launch().launcher);
  return 2;
}

}  // namespace sf
#endif  // !SF_HAVE_MPI
