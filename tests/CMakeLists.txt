find_package(GTest REQUIRED)
include(GoogleTest)
# One test binary over every tests/<module>/*_test.cpp (mirrors src/).
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT test_sources)
  return()
endif()
add_executable(sf_tests ${test_sources})
target_link_libraries(sf_tests PRIVATE sf_experiment sf_viewer sf_sim GTest::gtest_main)
target_compile_definitions(sf_tests PRIVATE SF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            SF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(sf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS unit)
# Shell-level tests (CLI behaviour, bad inputs, kill/resume, browser) live in tests/cli/*.sh.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${cli_tests})
  get_filename_component(stem ${script} NAME_WE)
  add_test(NAME cli.${stem} COMMAND bash ${script} $<TARGET_FILE:swarmforage> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${stem} PROPERTIES TIMEOUT 600)
endforeach()
