#include "cluster/mpi_env.h"

#include <fmt/format.h>
#if SF_HAVE_MPI
#include <mpi.h>
#endif

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace sf {

namespace {

std::optional<int> parse_count(const char* text) {
  if (text == nullptr) return std::nullopt;
  int value = 0;
  const char* end = text + std::strlen(text);
  auto [ptr, ec] = std::from_chars(text, end, value);
  if (ec != std::errc() || ptr != end || value < 1) return std::nullopt;
  return value;
}

}  // namespace

MpiLaunch detect_mpi_launch(const EnvLookup& lookup) {
  const auto get = [&](const char* name) -> const char* {
    return lookup ? lookup(name) : std::getenv(name);
  };
  MpiLaunch launch;
  if (get("OMPI_COMM_WORLD_SIZE") != nullptr) {
    launch = {true, "mpirun", parse_count(get("OMPI_COMM_WORLD_SIZE"))};
  } else if (get("PMIX_RANK") != nullptr) {
    launch = {true, "pmix", std::nullopt};
  } else if (get("PMI_RANK") != nullptr && get("PMI_SIZE") != nullptr) {
    launch = {true, "pmi", parse_count(get("PMI_SIZE"))};
  } else if (get("SLURM_PROCID") != nullptr && get("SLURM_STEP_ID") != nullptr) {
    launch = {true, "srun", parse_count(get("SLURM_STEP_NUM_TASKS"))};
  }
  // srun with PMIx/PMI also sets SLURM_STEP_NUM_TASKS: prefer it when the PMI layer is silent.
  if (launch.launched && !launch.declared_size && get("SLURM_STEP_ID") != nullptr)
    launch.declared_size = parse_count(get("SLURM_STEP_NUM_TASKS"));
  return launch;
}

bool mpi_launched() { return detect_mpi_launch().launched; }

#if SF_HAVE_MPI  // else mpi_off.cpp
void check_mpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(rc, text, &length) != MPI_SUCCESS) length = 0;
  throw MpiError(fmt::format("MPI: {}: {}", what, std::string(text, length)));
}

MpiSession::MpiSession(const MpiLaunch& launch) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw MpiError("MPI: MPI_Init_thread failed");
  check_mpi(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  check_mpi(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check_mpi(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  MPI_Comm node = MPI_COMM_NULL;
  check_mpi(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node),
            "MPI_Comm_split_type");
  check_mpi(MPI_Comm_size(node, &node_size_), "MPI_Comm_size");
  MPI_Comm_free(&node);
  char name[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  check_mpi(MPI_Get_processor_name(name, &length), "MPI_Get_processor_name");
  host_.assign(name, length);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw MpiError("MPI: the MPI library does not support threads (MPI_THREAD_FUNNELED)");
  }
  if (launch.declared_size && *launch.declared_size != size_) {
    MPI_Finalize();
    throw MpiError(fmt::format(
        "{} started {} processes but MPI sees {} (no MPI wire-up: with srun use --mpi=pmix, "
        "see docs/cluster.md)",
        launch.launcher, *launch.declared_size, size_));
  }
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int status) {
  std::fflush(stdout);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);  // MPI_Abort should not return; make sure nothing else runs
}

int default_threads_per_rank(const MpiSession& session) {
  const unsigned cores = std::thread::hardware_concurrency();
  const int per_rank = static_cast<int>(cores) / std::max(session.node_size(), 1);
  return std::max(per_rank, 1);
}

#endif  // SF_HAVE_MPI

}  // namespace sf
