# `cmake --install build [--prefix P]` (make install) and `make deb` (CPack):
#   P/bin/swarmforage
#   P/share/swarmforage/analysis/      the report's Python package (found from bin/../share)
#   P/share/swarmforage/experiments/   the paper's experiment and sweep files
#   P/share/swarmforage/data/argos/    the ARGoS reference suite of bench-fidelity
#   P/share/man/man1/swarmforage*.1    one page per subcommand, generated from --help
#   P/share/bash-completion/completions/swarmforage
include(GNUInstallDirs)
set(sf_share ${CMAKE_INSTALL_DATADIR}/swarmforage)
install(TARGETS swarmforage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY analysis/swarmforage_analysis DESTINATION ${sf_share}/analysis
        PATTERN __pycache__ EXCLUDE)
install(DIRECTORY experiments/ DESTINATION ${sf_share}/experiments)
install(DIRECTORY data/argos DESTINATION ${sf_share}/data)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Man pages and completion from the binary's own help (scripts/cli_docs.py), part of `all`
# but not of the swarmforage target that `make demo` builds.
find_program(SF_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SF_PYTHON3)
  set(sf_cli_docs ${PROJECT_BINARY_DIR}/cli-docs)
  add_custom_command(
    OUTPUT ${sf_cli_docs}/stamp
    COMMAND ${SF_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/cli_docs.py $<TARGET_FILE:swarmforage>
            ${sf_cli_docs}
    COMMAND ${CMAKE_COMMAND} -E touch ${sf_cli_docs}/stamp
    DEPENDS swarmforage ${PROJECT_SOURCE_DIR}/scripts/cli_docs.py
    COMMENT "Man pages and bash completion from swarmforage --help" VERBATIM)
  add_custom_target(sf_cli_docs ALL DEPENDS ${sf_cli_docs}/stamp)
  install(DIRECTORY ${sf_cli_docs}/man1 DESTINATION ${CMAKE_INSTALL_MANDIR})
  install(FILES ${sf_cli_docs}/completion/swarmforage
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
else()
  message(STATUS "swarmforage: no /usr/bin/python3, so no man pages or completion")
endif()

# make deb: build/swarmforage_<version>_<arch>.deb
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME swarmforage)
set(CPACK_PACKAGE_VENDOR "swarmforage")
set(CPACK_PACKAGE_CONTACT "swarmforage developers <swarmforage@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "fast, deterministic simulator of central-place foraging robot swarms")
set(CPACK_PACKAGE_INSTALL_DIRECTORY swarmforage)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The report (share/swarmforage/analysis) runs on Debian's Python.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3, python3-numpy, python3-scipy, python3-pandas, python3-matplotlib")
include(CPack)
