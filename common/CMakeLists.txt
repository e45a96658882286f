# The build's revision, regenerated at every build (a configure-time value would go stale).
set(DOCK_GIT_REVISION "unknown" CACHE STRING "Revision --version prints when the sources are not a git checkout")
set(DOCK_REVISION_C ${CMAKE_CURRENT_BINARY_DIR}/dock_revision.c)
add_custom_target(dock_revision ALL BYPRODUCTS ${DOCK_REVISION_C}
                  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${DOCK_REVISION_C}
                          -DFALLBACK=${DOCK_GIT_REVISION} -P ${PROJECT_SOURCE_DIR}/cmake/dock_revision.cmake
                  COMMENT "git revision for --version" VERBATIM)

add_library(dock_common STATIC dock_status.c dock_params.c dock_scenario_file.c dock_scenario_text.c dock_cli.c dock_opt.c dock_version.c dock_paths.c
                               ${DOCK_REVISION_C})
add_dependencies(dock_common dock_revision)
target_include_directories(dock_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_common PUBLIC PkgConfig::INIH m)
set_source_files_properties(dock_version.c PROPERTIES COMPILE_DEFINITIONS "DOCK_VERSION=\"${PROJECT_VERSION}\"")
# installed data is found from the executable by this relative path (dock_paths.h), never an absolute one
file(RELATIVE_PATH DOCK_REL_DATADIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/impact_docking)
set_source_files_properties(dock_paths.c PROPERTIES COMPILE_DEFINITIONS "DOCK_REL_DATADIR=\"${DOCK_REL_DATADIR}\"")
dock_export_library(dock_common common dock_params.h dock_scenario_text.h dock_status.h dock_exit.h dock_opt.h dock_cli.h dock_version.h dock_paths.h)

# The option library's unit tests live next to it: every error path and the help text.
add_executable(test_dock_opt test_dock_opt.c)
target_link_libraries(test_dock_opt PRIVATE dock_common PkgConfig::CUNIT)
target_include_directories(test_dock_opt PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME cli_option_library_unit COMMAND test_dock_opt)
# ... and every program uses it: no hand-written option loop left anywhere (tests/check_option_loops.py)
add_test(NAME cli_no_hand_written_option_loop COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_option_loops.py
                                                      ${PROJECT_SOURCE_DIR})

# Every C and C++ file as the project's .clang-format writes it (scripts/check_format.sh)
add_test(NAME code_formatted_as_clang_format_writes_it COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check_format.sh
                                                               ${PROJECT_SOURCE_DIR})
set_tests_properties(code_formatted_as_clang_format_writes_it PROPERTIES SKIP_RETURN_CODE 77)

# No function of the tree over 80 lines (dds/ and components/ excluded until their split lands).
add_test(NAME code_no_function_over_80_lines COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py
                                                     ${PROJECT_SOURCE_DIR})
