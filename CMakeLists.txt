cmake_minimum_required(VERSION 3.25)
project(swarmforage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SF_WERROR "Treat warnings as errors" OFF)
option(SF_SANITIZE "Build with ASan+UBSan" OFF)
option(SF_TSAN "Build with ThreadSanitizer" OFF)
option(SF_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(SF_BUILD_TESTS "Build tests" ON)
option(SF_BUILD_BENCH "Build benchmarks" ON)
# Open MPI: AUTO builds the MPI runner when Open MPI is found (a laptop without it still
# builds), ON requires it (make test), OFF leaves it out.
set(SF_MPI AUTO CACHE STRING "MPI runner: AUTO (on when found), ON (required) or OFF")
set_property(CACHE SF_MPI PROPERTY STRINGS AUTO ON OFF)
# The Python module (python/, docs/python.md): on when pybind11 is found, built against
# Debian's /usr/bin/python3 unless -DPython_EXECUTABLE says otherwise. Not in sanitizer or
# fuzz builds (the interpreter is not instrumented).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(sf_python_default OFF)
if(NOT SF_SANITIZE AND NOT SF_TSAN AND NOT SF_FUZZ)
  find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
    set(sf_python_default ${pybind11_FOUND})
  endif()
endif()
option(SF_PYTHON "Build the Python module swarmforage (pybind11)" ${sf_python_default})

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt and friends without errno writes: inlined, still correctly rounded (IEEE), so results
# stay bit-identical across runs.
add_compile_options(-fno-math-errno)
if(SF_PYTHON)
  # The folder libraries link into the module (a shared object) as well as into the binary;
  # no semantic interposition keeps the binary's inlining (and speed) as without -fPIC.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
if(SF_WERROR)
  add_compile_options(-Werror)
endif()
if(SF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SF_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(SF_SANITIZE OR SF_TSAN)
  # assert() stays on under the sanitizers, whatever the build type: -UNDEBUG comes after the
  # build type's -DNDEBUG on the compile line.
  add_compile_options(-UNDEBUG)
endif()

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# libpng decodes resource density masks in src/config (the world floor must not need cairo).
pkg_check_modules(LIBPNG IMPORTED_TARGET libpng)
if(NOT LIBPNG_FOUND)
  message(FATAL_ERROR "libpng not found: install the Debian package libpng-dev (scripts/deps.sh)")
endif()
find_package(CLI11 CONFIG REQUIRED)
# pugixml reads ARGoS experiment files (swarmforage import-argos, src/argos_import).
find_package(pugixml CONFIG QUIET)
if(NOT pugixml_FOUND)
  message(FATAL_ERROR "swarmforage needs pugixml (import-argos reads ARGoS XML files): "
                      "install the Debian package libpugixml-dev (scripts/deps.sh runtime)")
endif()
if(SF_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
  set(SF_HAVE_MPI ${MPI_CXX_FOUND})
elseif(SF_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(SF_HAVE_MPI ON)
else()
  set(SF_HAVE_MPI OFF)
endif()
message(STATUS "swarmforage: MPI runner ${SF_HAVE_MPI} (SF_MPI=${SF_MPI})")

# Provenance (src/experiment/build_info.h): version, compiler, build type and flags at
# configure time; the git description at every build, in a header of its own.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(sf_compile_options COMPILE_OPTIONS)
list(JOIN sf_compile_options " " sf_compile_options)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${sf_compile_options}"
       SF_BUILD_FLAGS)
if(SF_HAVE_MPI)
  set(SF_HAVE_MPI_01 1)
else()
  set(SF_HAVE_MPI_01 0)
endif()
set(SF_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
configure_file(cmake/build_config.h.in ${SF_GENERATED_DIR}/build_config.h @ONLY)
add_custom_target(sf_build_git
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SF_GENERATED_DIR}/build_git.h
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${SF_GENERATED_DIR}/build_git.h
  COMMENT "" VERBATIM)

# One target per folder; a folder links only the folders below it in this list.
add_subdirectory(src/core)
add_subdirectory(src/spatial)
add_subdirectory(src/world)
add_subdirectory(src/motion)
add_subdirectory(src/clustering)
add_subdirectory(src/controllers)
add_subdirectory(src/sim)
add_subdirectory(src/config)
add_subdirectory(src/viewer)
add_subdirectory(src/sweep)
add_subdirectory(src/cluster)
add_subdirectory(src/fidelity)
add_subdirectory(src/argos_import)
add_subdirectory(src/store)
add_subdirectory(src/evolve)
add_subdirectory(src/cli)
add_subdirectory(apps/swarmforage)

if(SF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SF_PYTHON)
  add_subdirectory(python)
endif()
if(SF_BUILD_BENCH AND NOT SF_SANITIZE AND NOT SF_TSAN)
  add_subdirectory(bench)
endif()
if(SF_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/install.cmake)
