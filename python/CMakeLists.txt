# The Python package swarmforage (docs/python.md): python/swarmforage/*.py and the extension
# swarmforage._core, laid out in build/python with the analysis package beside them, so that
# PYTHONPATH=build/python imports it from the build tree exactly as after installing.
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(sf_python_tree ${PROJECT_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation of two small files (and its lto-wrapper notes).
pybind11_add_module(sf_python MODULE NO_EXTRAS bindings.cpp trajectory.cpp)
target_include_directories(sf_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_python PRIVATE sf_cli sf_viewer)
set_target_properties(sf_python PROPERTIES OUTPUT_NAME _core
                                           LIBRARY_OUTPUT_DIRECTORY ${sf_python_tree}/swarmforage)

file(GLOB sf_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmforage/*.py)
file(GLOB sf_analysis_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/analysis/swarmforage_analysis/*.py)
set(sf_python_stamp ${sf_python_tree}/.copied)
add_custom_command(
  OUTPUT ${sf_python_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${sf_python_sources} ${sf_python_tree}/swarmforage
  COMMAND ${CMAKE_COMMAND} -E make_directory ${sf_python_tree}/swarmforage_analysis
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${sf_analysis_sources}
          ${sf_python_tree}/swarmforage_analysis
  COMMAND ${CMAKE_COMMAND} -E touch ${sf_python_stamp}
  DEPENDS ${sf_python_sources} ${sf_analysis_sources}
  COMMENT "Python package swarmforage -> ${sf_python_tree}")
add_custom_target(sf_python_package ALL DEPENDS ${sf_python_stamp})
add_dependencies(sf_python sf_python_package)

# Installed beside the analysis package in the interpreter's directory under the prefix
# (Debian: lib/python3.X/dist-packages, on sys.path for /usr/local).
if(EXISTS /etc/debian_version)
  set(sf_python_packages dist-packages)
else()
  set(sf_python_packages site-packages)
endif()
set(SF_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${sf_python_packages}"
    CACHE STRING "Where `cmake --install` puts the Python packages, relative to the prefix")
install(TARGETS sf_python LIBRARY DESTINATION ${SF_PYTHON_INSTALL_DIR}/swarmforage)
install(FILES ${sf_python_sources} DESTINATION ${SF_PYTHON_INSTALL_DIR}/swarmforage)
install(FILES ${sf_analysis_sources} DESTINATION ${SF_PYTHON_INSTALL_DIR}/swarmforage_analysis)

if(SF_BUILD_TESTS)
  # pytest from Debian (python3-pytest), on the interpreter the module was built for.
  add_test(NAME python.api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(
    python.api PROPERTIES
    ENVIRONMENT "PYTHONPATH=${sf_python_tree};SWARMFORAGE_BIN=$<TARGET_FILE:swarmforage>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600 LABELS python RUN_SERIAL TRUE)
  add_test(NAME python.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed.sh
                                       ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${Python_EXECUTABLE})
  set_tests_properties(python.install PROPERTIES TIMEOUT 120 LABELS python)
endif()
