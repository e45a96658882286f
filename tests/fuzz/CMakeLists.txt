# Hardening against bad input (issue 5, item 5): the sample checks, the fuzz targets run for a
# bounded time, and valgrind on a full dock-sim run. Included from tests/security/CMakeLists.txt
# (the checks are DDS glue).

# The sample checks: what each kind of bad sample is refused for.
dock_add_cunit_test(test_sample_checks test_sample_checks.c)
target_link_libraries(test_sample_checks PRIVATE dock_node dock_gnc dock_plant_msg dock_latch_msg dock_gnc_msg)
target_compile_definitions(test_sample_checks PRIVATE DOCK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_tests_properties(test_sample_checks PROPERTIES TIMEOUT 30 LABELS hardening)

# ... and that they refuse nothing a correct stack sends (coast and guided approaches).
add_executable(dock-sample-audit dock_sample_audit.c)
target_link_libraries(dock-sample-audit PRIVATE dock_node dock_plant_msg dock_latch_msg dock_gnc_msg)
set_target_properties(dock-sample-audit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
foreach(run "coast;95" "guided;96")
  list(GET run 0 kind)
  list(GET run 1 domain)
  set(flags "")
  if(kind STREQUAL "guided")
    set(flags --set approach=guided)
  endif()
  add_test(NAME hardening_sample_checks_refuse_nothing_of_a_${kind}_run
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/audit_run.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/audit_${kind} ${domain} ${flags})
  set_tests_properties(hardening_sample_checks_refuse_nothing_of_a_${kind}_run PROPERTIES
                       TIMEOUT 90 LABELS "dds;hardening" ENVIRONMENT "CYCLONEDDS_URI=")
endforeach()

# Every fuzz target for a bounded time: directly when this is a fuzz build (-DDOCK_FUZZ=ON with
# clang), else from a clang fuzz build of its own in this build tree (failing when clang or
# libFuzzer is missing: CI installs every tool). DOCK_FUZZ_SECONDS in the environment lengthens the runs.
set(FUZZ_RUN sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh)
if(DOCK_FUZZ)
  foreach(t ${DOCK_FUZZ_TARGETS})
    add_test(NAME fuzz_${t}_runs_bounded COMMAND ${FUZZ_RUN} one $<TARGET_FILE:${t}> 10 ${CMAKE_CURRENT_BINARY_DIR}/${t})
    set_tests_properties(fuzz_${t}_runs_bounded PROPERTIES TIMEOUT 120 LABELS "fuzz;hardening")
  endforeach()
elseif(NOT DOCK_SANITIZE)
  # (a sanitizer build runs the suite under ASan/UBSan already; the fuzz build is this one's job)
  add_test(NAME fuzz_targets_build_and_run_bounded
           COMMAND ${FUZZ_RUN} build ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz-build 3 ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz_targets_build_and_run_bounded PROPERTIES TIMEOUT 400 LABELS "fuzz;hardening"
                       RUN_SERIAL TRUE)
endif()

# valgrind on a full dock-sim run of case F (not under ASan, which it cannot run beside).
if(NOT DOCK_SANITIZE)
  add_test(NAME valgrind_dock_sim_case_F_clean
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_sim.sh $<TARGET_FILE:dock-sim> ${CMAKE_SOURCE_DIR}/scenarios/case_F.ini
                   ${CMAKE_CURRENT_BINARY_DIR}/valgrind)
  set_tests_properties(valgrind_dock_sim_case_F_clean PROPERTIES TIMEOUT 300 LABELS hardening)
endif()
