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
# dock-doctor lists the docking's active faults (issue 24, item 5; domain 188, real time: alone)
conf_add_test(conformance_doctor_lists_active_faults_realtime 188 60 sh ${HERE}/doctor_faults.sh ${CONF_BIN} ${CONF_WORK}/doctor_faults 188)
set_tests_properties(conformance_doctor_lists_active_faults_realtime PROPERTIES RUN_SERIAL TRUE)
conf_add_test(conformance_incompatible_qos_reported_and_explained 81 30
              sh ${HERE}/incompatible_qos.sh ${CONF_BIN} ${CONF_TBIN} ${CONF_WORK}/incompatible 81)
conf_add_test(conformance_deadline_miss_reported 82 60 sh ${HERE}/deadline_miss.sh ${CONF_BIN} ${CONF_WORK}/deadline 82)
conf_add_test(conformance_doctor_exits_1_when_endpoints_missing 83 20 sh ${HERE}/missing_endpoints.sh ${CONF_BIN} 83)
conf_add_test(conformance_late_joiner_gets_documented_history_only 84 60
              sh ${HERE}/late_joiner.sh ${CONF_BIN} ${CONF_TBIN} ${CONF_WORK}/late_joiner 84)

# The kit (dock-conformance, docs/conformance.md "The kit"): the reference components pass in each
# role; each negative candidate (dock-bad-commander in dock-impedance's role, one fault each) is
# caught by the check named for its fault. Domains 85-89; each test its own domain at a time.
set(KIT sh ${HERE}/kit.sh ${CONF_BIN} ${CONF_TBIN})
foreach(role dock-impedance dock-latch-monitor dock-gnc dock-recorder dock-plant)
  conf_add_test(conformance_kit_reference_${role}_passes 85 180 ${KIT} ${CONF_WORK}/kit_${role} 85 ${role} ${role} lockstep pass -)
  set_tests_properties(conformance_kit_reference_${role}_passes PROPERTIES RESOURCE_LOCK dds_domain_85
                       FIXTURES_SETUP conformance_matrix)
endforeach()
# GNC guided (it thrusts): the second mode of the GNC role
conf_add_test(conformance_kit_reference_dock-gnc_guided_passes 115 180 ${KIT} ${CONF_WORK}/kit_gnc_guided 115 dock-gnc
              dock-gnc lockstep pass -)
set_tests_properties(conformance_kit_reference_dock-gnc_guided_passes PROPERTIES FIXTURES_SETUP conformance_matrix)
set_property(TEST conformance_kit_reference_dock-gnc_guided_passes APPEND PROPERTY ENVIRONMENT
             "KIT_FLAGS=--set approach=guided --set settle_time=6")
# a recorder stalled 1.5 s mid-run loses KEEP_LAST samples (the writers replace what it has not
# acknowledged): the kit says so and does not blame the candidate, which answered every step
conf_add_test(conformance_kit_stalled_recorder_not_blamed_on_the_candidate 124 180 ${KIT} ${CONF_WORK}/kit_stalled 124
              dock-latch-monitor dock-latch-monitor lockstep pass "lost to a recorder that fell behind")
set_property(TEST conformance_kit_stalled_recorder_not_blamed_on_the_candidate APPEND PROPERTY ENVIRONMENT
             "KIT_FLAGS=--stall-recorder 1.5")
# not in the sanitized build: five sanitized processes at 1 kHz saturate 2 cores, and the
# controller's 100 ms lease lapsed at step 0 (a fault the check rightly names); docs/testing.md
if(NOT DOCK_SANITIZE)
  conf_add_test(conformance_kit_reference_impedance_realtime_passes 86 180
                ${KIT} ${CONF_WORK}/kit_impedance_rt 86 dock-impedance dock-impedance realtime pass -)
  set_tests_properties(conformance_kit_reference_impedance_realtime_passes PROPERTIES RUN_SERIAL TRUE
                       FIXTURES_SETUP conformance_matrix)
endif()
# The negatives test the kit's checks (Python), which a sanitizer does not see; the bad commander
# and the reference nodes are sanitized in tests/dds (hostile_commands.sh). Only in the normal build:
# seven more runs of five sanitized processes took minutes of CI's limit for no new coverage.
if(NOT DOCK_SANITIZE)
  conf_add_test(conformance_kit_negative_wrong_law_caught 87 180 ${KIT} ${CONF_WORK}/kit_neg_law 87 dock-impedance
                dock-bad-commander lockstep run_matches_reference "byte for byte" DOCK_BAD_CONST=50)
  conf_add_test(conformance_kit_negative_skipped_step_caught 88 180 ${KIT} ${CONF_WORK}/kit_neg_skip 88 dock-impedance
                dock-bad-commander lockstep lockstep_answers "missing (first [300])" DOCK_BAD_SKIP_AT=300)
  conf_add_test(conformance_kit_negative_no_running_health_caught 89 180 ${KIT} ${CONF_WORK}/kit_neg_health 89
                dock-impedance dock-bad-commander lockstep health_states "RUNNING, then DONE" DOCK_BAD_NO_RUNNING=1)
  conf_add_test(conformance_kit_negative_wrong_qos_caught 87 180 ${KIT} ${CONF_WORK}/kit_neg_qos 87 dock-impedance
                dock-bad-commander lockstep discovery_and_qos "RELIABILITY BEST_EFFORT" DOCK_BAD_QOS=best_effort)
  conf_add_test(conformance_kit_negative_late_answer_caught 86 180 ${KIT} ${CONF_WORK}/kit_neg_late 86 dock-impedance
                dock-bad-commander realtime liveliness_and_deadline "within 10 ms of its step" DOCK_BAD_LATE_MS=15)
  set_tests_properties(conformance_kit_negative_late_answer_caught PROPERTIES RUN_SERIAL TRUE)
  # the type on the wire (the kit's capture): an @appendable ActuatorCommand, one without its key
  conf_add_test(conformance_kit_negative_wrong_extensibility_caught 109 180 ${KIT} ${CONF_WORK}/kit_neg_ext 109
                dock-impedance dock-bad-commander lockstep type_on_the_wire "offers XCDR2" DOCK_BAD_TYPE=appendable)
  conf_add_test(conformance_kit_negative_wrong_key_caught 110 180 ${KIT} ${CONF_WORK}/kit_neg_key 110
                dock-impedance dock-bad-commander lockstep type_on_the_wire "no key (entity kind)" DOCK_BAD_TYPE=keyless)
  set_tests_properties(conformance_kit_negative_wrong_law_caught conformance_kit_negative_wrong_qos_caught
                       PROPERTIES RESOURCE_LOCK dds_domain_87)
endif()
add_test(NAME conformance_roles_doc_matches_code
         COMMAND sh ${HERE}/check_roles_doc.sh ${CONF_BIN}/dock-conformance ${CMAKE_SOURCE_DIR}/docs/roles.md)
set_tests_properties(conformance_roles_doc_matches_code PROPERTIES TIMEOUT 30 LABELS conformance)
