#pragma once
// `swarmforage sweep` under an MPI launcher (mpirun, srun): rank 0 runs the ordinary sweep
// command (checks, store, resume, progress, summary) with the MPI farm in place of the thread
// pool; the other ranks simulate the runs it hands out and send the results back. The store
// is written by rank 0 only and holds exactly what the threaded sweep writes (apart from
// wall_s). See docs/cluster.md.
#include "cli/sweep_command.h"
#include "cluster/mpi_env.h"

namespace sf {

/// Exit status as run_sweep_command; 1 also when a worker rank is lost (finished runs are
/// kept: run the same command to resume), 2 when MPI cannot be set up. With one rank it is
/// the threaded sweep.
int run_mpi_sweep_command(const SweepOptions& options);

}  // namespace sf
