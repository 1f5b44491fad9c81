find_package(GTest REQUIRED)
include(GoogleTest)
# One test binary over every tests/<module>/*_test.cpp (mirrors src/).
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT test_sources)
  return()
endif()
# The tests that run threads (sweep runner, resume, determinism across thread counts, the
# evolve task runner): in the TSan build they form a binary of their own, label `threads`, so
# that build compiles a few test files only (make test-tsan).
set(thread_test_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/experiment/sweep_runner_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/experiment/sweep_determinism_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/experiment/sweep_resume_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/experiment/evolve_run_test.cpp)
if(SF_TSAN)
  add_executable(sf_threads_tests ${thread_test_sources})
  target_link_libraries(sf_threads_tests PRIVATE sf_cli GTest::gtest_main)
  target_compile_definitions(sf_threads_tests PRIVATE SF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      SF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(sf_threads_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS threads)
endif()
add_executable(sf_tests ${test_sources})
target_link_libraries(sf_tests PRIVATE sf_cli GTest::gtest_main)
target_compile_definitions(sf_tests PRIVATE SF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            SF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(sf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS unit)
# Shell-level tests (CLI behaviour, bad inputs, kill/resume, browser) live in tests/cli/*.sh.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${cli_tests})
  get_filename_component(stem ${script} NAME_WE)
  add_test(NAME cli.${stem} COMMAND bash ${script} $<TARGET_FILE:swarmforage> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${stem} PROPERTIES TIMEOUT 600 LABELS cli SKIP_RETURN_CODE 77)
endforeach()
# The robustness tests also run against the ASan+UBSan binary (make test-asan).
foreach(stem bad_inputs crash_safety concurrency outputs)
  if(TEST cli.${stem})
    set_tests_properties(cli.${stem} PROPERTIES LABELS "cli;robustness")
  endif()
endforeach()
# The floors: no file includes a folder on its own floor or above (scripts/check_includes.sh).
add_test(NAME layout.includes COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_includes.sh
                                      ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.includes PROPERTIES TIMEOUT 60 LABELS "unit;layout")
