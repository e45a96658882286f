# DDS conformance (issue 6): against the real processes on loopback (their built-in loopback-only
# config), each test on its own domain (80-89) with a TIMEOUT.
add_executable(dock-qos-offender dock_qos_offender.c)
target_link_libraries(dock-qos-offender PRIVATE dock_node)
set_target_properties(dock-qos-offender PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

add_executable(dock-late-joiner dock_late_joiner.c)
target_link_libraries(dock-late-joiner PRIVATE dock_node)
set_target_properties(dock-late-joiner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(CONF_BIN ${CMAKE_BINARY_DIR}/bin)
set(CONF_TBIN ${CMAKE_BINARY_DIR}/tests)
set(CONF_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})

function(conf_add_test name domain timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;conformance"
                       ENVIRONMENT "CYCLONEDDS_URI=;DOCK_TEST_DOMAIN=${domain}")
endfunction()

add_test(NAME conformance_doc_matches_code
         COMMAND sh ${HERE}/check_conformance_doc.sh ${CONF_BIN}/dock-doctor ${CMAKE_SOURCE_DIR}/docs/conformance.md)
set_tests_properties(conformance_doc_matches_code PROPERTIES TIMEOUT 10 LABELS conformance)
conf_add_test(conformance_discovery_matches_table_and_idl 80 60 sh ${HERE}/healthy_doctor.sh ${CONF_BIN} ${CONF_WORK}/healthy 80)
conf_add_test(conformance_incompatible_qos_reported_and_explained 81 30
              sh ${HERE}/incompatible_qos.sh ${CONF_BIN} ${CONF_TBIN} ${CONF_WORK}/incompatible 81)
conf_add_test(conformance_deadline_miss_reported 82 60 sh ${HERE}/deadline_miss.sh ${CONF_BIN} ${CONF_WORK}/deadline 82)
conf_add_test(conformance_doctor_exits_1_when_endpoints_missing 83 20 sh ${HERE}/missing_endpoints.sh ${CONF_BIN} 83)
conf_add_test(conformance_late_joiner_gets_documented_history_only 84 60
              sh ${HERE}/late_joiner.sh ${CONF_BIN} ${CONF_TBIN} ${CONF_WORK}/late_joiner 84)
