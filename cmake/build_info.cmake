# Run at every build (target sf_build_git): writes OUT with the source tree's git description,
# or "unknown" outside git. configure_file rewrites OUT only when the text changes, so a build
# without a new commit recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE SF_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_status ERROR_QUIET)
if(NOT git_status EQUAL 0 OR SF_GIT_DESCRIBE STREQUAL "")
  set(SF_GIT_DESCRIBE "unknown")
endif()
configure_file("${SOURCE_DIR}/cmake/build_git.h.in" "${OUT}" @ONLY)
