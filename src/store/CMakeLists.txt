# The SQLite result store, claims of processes sharing it, export.
sf_folder_library(sf_store sf_sweep sf_config PkgConfig::SQLITE3 fmt::fmt)
# build_info.cpp includes the generated headers (CMakeLists.txt, cmake/build_info.cmake).
target_include_directories(sf_store PRIVATE ${SF_GENERATED_DIR})
add_dependencies(sf_store sf_build_git)
