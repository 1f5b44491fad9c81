# MPI: environment, the task farm (rank 0) and its workers, the run codec. Without Open MPI
# (SF_MPI, CMakeLists.txt) mpi_off.cpp stands in for the farm and its workers.
sf_folder_library(sf_cluster sf_core sf_sim fmt::fmt Threads::Threads)
if(SF_HAVE_MPI)
  target_link_libraries(sf_cluster PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sf_cluster PRIVATE SF_HAVE_MPI=1)
else()
  target_compile_definitions(sf_cluster PRIVATE SF_HAVE_MPI=0)
endif()
