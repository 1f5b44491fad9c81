sf_folder_library(sf_experiment sf_core sf_sim sf_viewer PkgConfig::TOMLPP PkgConfig::SQLITE3 fmt::fmt Threads::Threads MPI::MPI_CXX)
