#pragma once
// MPI launch detection and the MPI session. swarmforage initialises MPI only when a launcher
// started it (mpirun/mpiexec, srun, any PMI/PMIx launcher) and only for the commands that can
// use it (sweep, evolve); every other command, and any command run without a launcher, never
// touches MPI. See docs/cluster.md.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace sf {

/// An MPI call failed or the job cannot be set up; what() is one line.
class MpiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the environment says about how this process was started.
struct MpiLaunch {
  bool launched = false;  ///< a launcher started this process: MPI must be initialised
  std::string launcher;   ///< "mpirun", "pmix", "pmi", "srun" (empty when not launched)
  /// Number of processes the launcher started, if it says (OMPI_COMM_WORLD_SIZE, PMI_SIZE,
  /// SLURM_STEP_NUM_TASKS); compared with MPI's size to catch a launch without wire-up.
  std::optional<int> declared_size;
};

using EnvLookup = std::function<const char*(const char*)>;

/// Reads OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK + PMI_SIZE, and SLURM_PROCID inside an srun
/// step (SLURM_STEP_ID set; a batch script alone is not a launch). `lookup` defaults to getenv.
MpiLaunch detect_mpi_launch(const EnvLookup& lookup = {});

/// True if this process was started by an MPI launcher (see detect_mpi_launch).
bool mpi_launched();

/// MPI_Init_thread (funnelled: only the thread that created the session calls MPI) with
/// MPI_ERRORS_RETURN on MPI_COMM_WORLD; MPI_Finalize in the destructor unless abort() ran.
/// At most one per process.
class MpiSession {
 public:
  explicit MpiSession(const MpiLaunch& launch);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this node (MPI_COMM_TYPE_SHARED), including this one.
  int node_size() const { return node_size_; }
  const std::string& host() const { return host_; }

  /// MPI_Abort(MPI_COMM_WORLD, status): the launcher ends every rank; does not return.
  [[noreturn]] void abort(int status);

 private:
  int rank_ = 0;
  int size_ = 1;
  int node_size_ = 1;
  std::string host_;
};

/// Throws MpiError "<what>: <MPI error string>" unless rc is MPI_SUCCESS.
void check_mpi(int rc, const char* what);

/// Default worker threads per rank: the node's cores shared among the ranks on it (>= 1).
int default_threads_per_rank(const MpiSession& session);

}  // namespace sf
