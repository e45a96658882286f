# DDS Security (issue 5, item 4): test PKI, encryption on the wire, authentication and access
# control. Every participant runs on loopback only (the four-hosts test: in namespaces it makes);
# each test has its own domain id (90-99, 180-182) and a
# TIMEOUT. The PKI (private keys included) is made at test time in this build directory.

add_executable(dock-sec-probe dock_sec_probe.c)
target_link_libraries(dock-sec-probe PRIVATE dock_node)
set_target_properties(dock-sec-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# A forged, unauthenticated participant-message dispose (docs/security-pmd.md); no DDS, 127.0.0.1 only.
add_executable(dock-forge-pmd dock_forge_pmd.c)
set_target_properties(dock-forge-pmd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(SEC_TEST sh ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh)
set(SEC_PKI ${CMAKE_CURRENT_BINARY_DIR}/pki)
set(SEC_ARGS ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests ${CMAKE_SOURCE_DIR} ${SEC_PKI})

# A sanitized build runs several times slower: its time figures are the normal build's.
set(PMD_ENV "CYCLONEDDS_URI=")
if(DOCK_SANITIZE)
  set(PMD_ENV "CYCLONEDDS_URI=;DOCK_SANITIZED=1")
endif()
# security_add_test(NAME CASE DOMAIN TIMEOUT)
function(security_add_test name case domain timeout)
  add_test(NAME ${name} COMMAND ${SEC_TEST} ${case} ${SEC_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/${case} ${domain})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;security" FIXTURES_REQUIRED security_pki
                       ENVIRONMENT "${PMD_ENV}")
endfunction()

add_test(NAME security_make_test_pki COMMAND ${SEC_TEST} pki ${SEC_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/pki_check 0)
set_tests_properties(security_make_test_pki PROPERTIES TIMEOUT 120 LABELS security FIXTURES_SETUP security_pki)

security_add_test(security_stack_latches_encrypted_no_topic_name_on_lo encrypted 90 150)
security_add_test(security_participant_without_credentials_discovers_nothing no-creds 91 120)
security_add_test(security_no_actuator_write_grant_no_writer_plant_gets_nothing no-write 92 120)
security_add_test(security_tampered_permissions_refused_at_startup tampered-permissions 93 60)
security_add_test(security_tampered_governance_refused_at_startup tampered-governance 94 60)
security_add_test(security_avionics_configs_start_a_secure_participant avionics 97 90)
# Issue 10, "Security": refused identities and the whole access-control matrix (domains 180-194).
security_add_test(security_expired_foreign_ca_wrong_subject_identities_refused_never_join refused-identity 181 90)
security_add_test(security_every_ungranted_write_and_read_refused_forged_grant_matches_nobody matrix 182 90)

# The secured stack on the four namespace hosts, one identity per component (needs root, as the
# deploy tests; skipped, exit 77, without it).
add_test(NAME security_four_namespace_hosts_own_identities_case_F_matches_sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/secure_hosts.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_BINARY_DIR}/secure_hosts 180)
set_tests_properties(security_four_namespace_hosts_own_identities_case_F_matches_sim PROPERTIES TIMEOUT 150
                     LABELS "dds;security;deploy" ENVIRONMENT "CYCLONEDDS_URI=" SKIP_RETURN_CODE 77)

# A hostile peer (issue "Hostile peers on the bus", item 2; docs/security-pmd.md): one forged
# participant-message dispose naming dock-impedance, sent to the running plant before contact.
# The stack must ride through or end cleanly (forged_pmd.sh says what each process did). On
# Cyclone 0.10.2 the secured stack never re-authenticates the controller: that test fails today.
set(PMD_TEST sh ${CMAKE_CURRENT_SOURCE_DIR}/forged_pmd.sh)
add_test(NAME security_forged_pmd_dispose_stack_rides_through_or_ends_cleanly
         COMMAND ${PMD_TEST} ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/forged_pmd 98 lockstep realtime)
set_tests_properties(security_forged_pmd_dispose_stack_rides_through_or_ends_cleanly PROPERTIES
                     TIMEOUT 120 LABELS "dds;security" ENVIRONMENT "${PMD_ENV}")
# The forgery with a silent writer beside the controller, speaking once the controller is gone:
# never obeyed (a writer unmatched while alive counts as lapsed; the others in the role are
# written off; domain 183)
add_test(NAME security_forged_pmd_dispose_silent_writer_never_commands_the_actuator
         COMMAND ${PMD_TEST} --silent-writer ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/forged_pmd_silent 183 realtime)
set_tests_properties(security_forged_pmd_dispose_silent_writer_never_commands_the_actuator PROPERTIES
                     TIMEOUT 120 LABELS "dds;security" ENVIRONMENT "${PMD_ENV}" RUN_SERIAL TRUE)
# --security-dir: each process its own role's config from one keystore folder (domain 217)
add_test(NAME security_dir_gives_each_process_its_role_config_matches_sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/security_dir.sh ${CMAKE_BINARY_DIR}/bin ${SEC_PKI}
                 ${CMAKE_CURRENT_BINARY_DIR}/security_dir 217)
set_tests_properties(security_dir_gives_each_process_its_role_config_matches_sim PROPERTIES
                     TIMEOUT 150 LABELS "dds;security" FIXTURES_REQUIRED security_pki ENVIRONMENT "CYCLONEDDS_URI=")
# The same forgery naming dock-plant, sent to dock-latch-monitor: the plant's durable LatchSensor
# history comes again from step 0 and the monitor observes each step once (domain 218)
add_test(NAME security_forged_pmd_to_monitor_history_replay_observed_once_matches_sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/forged_pmd_monitor.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/forged_pmd_monitor 218)
set_tests_properties(security_forged_pmd_to_monitor_history_replay_observed_once_matches_sim PROPERTIES
                     TIMEOUT 150 LABELS "dds;security" ENVIRONMENT "CYCLONEDDS_URI=")
add_test(NAME security_forged_pmd_dispose_secure_stack_rides_through_or_ends_cleanly
         COMMAND ${PMD_TEST} --pki ${SEC_PKI} ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/forged_pmd_secure 99 secure-lockstep secure-realtime)
set_tests_properties(security_forged_pmd_dispose_secure_stack_rides_through_or_ends_cleanly PROPERTIES
                     TIMEOUT 120 LABELS "dds;security" FIXTURES_REQUIRED security_pki ENVIRONMENT "CYCLONEDDS_URI=")
# Riding through on the secured stack as deployed: Cyclone 0.10.2 does not authenticate the removed
# peer again, so the cut-off controller gives up after its step timeout (3 s, the plant's 10 s) and
# its supervisor starts it again (the unit's Restart=on-failure); the new participant authenticates
# afresh and is bound as the successor. Lockstep byte-identical to dock-sim; real time zero force
# for the outage, then the new controller's commands within the bound (domain 184)
# (a sanitized build runs the real-time case only: its secured lockstep takes 35,000 steps at about
# 400 a second, past the launcher's 80 s; the byte identity is the normal build's)
set(SUPERVISED_CASES secure-lockstep secure-realtime)
if(DOCK_SANITIZE)
  set(SUPERVISED_CASES secure-realtime)
endif()
add_test(NAME security_forged_pmd_dispose_secure_supervised_controller_rejoins
         COMMAND ${PMD_TEST} --supervise --pki ${SEC_PKI} ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/forged_pmd_supervised 184 ${SUPERVISED_CASES})
set_tests_properties(security_forged_pmd_dispose_secure_supervised_controller_rejoins PROPERTIES
                     TIMEOUT 150 LABELS "dds;security" FIXTURES_REQUIRED security_pki ENVIRONMENT "${PMD_ENV}")

# The minimal reproducer for the Cyclone DDS maintainers (built, not run by CTest).
add_subdirectory(pmd_reproducer)

# A grant that ends mid-run is warned about at start and named when the run fails (issue 16, item 7).
add_test(NAME security_expiring_grant_warned_and_named
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expiry.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/expiry 36)
set_tests_properties(security_expiring_grant_warned_and_named PROPERTIES TIMEOUT 90 LABELS "dds;security"
                     ENVIRONMENT "CYCLONEDDS_URI=")

# dock-keystore (issue 11, item 5): a deployment's CA kept apart and one keystore per host, one
# folder per role naming its files relative to itself (domains 103-105; ca-apart starts no DDS process).
function(keystore_add_test name case domain timeout)
  add_test(NAME ${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/keystore.sh ${case} ${CMAKE_BINARY_DIR}/bin
                                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/keystore_${case} ${domain})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;security" ENVIRONMENT "CYCLONEDDS_URI=")
endfunction()
keystore_add_test(security_keystore_moved_starts_the_stack_case_F_matches_sim moved 103 200)
keystore_add_test(security_keystore_ca_apart_never_in_keystore_or_installed ca-apart 0 120)
keystore_add_test(security_keystore_renew_one_host_others_untouched_case_F_matches_sim renew 104 200)
keystore_add_test(security_keystore_not_yet_valid_certificate_refused_at_start not-yet-valid 105 60)
keystore_add_test(security_keystore_modes_and_owners_checked_umask_its_own modes 0 60)
# Issue 28, item 1: 300 + 300 ComponentHealth samples of other dockings, before and during a secured
# run, from the recorder's identity: lockstep byte-identical, real-time verdict unchanged, flood
# recorded (domain 221)
add_test(NAME security_foreign_docking_flood_secured_run_unfrozen_matches_sim
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/foreign_flood.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
                 ${SEC_PKI} ${CMAKE_CURRENT_BINARY_DIR}/foreign_flood 221)
set_tests_properties(security_foreign_docking_flood_secured_run_unfrozen_matches_sim PROPERTIES
                     TIMEOUT 400 LABELS "dds;security" FIXTURES_REQUIRED security_pki ENVIRONMENT "${PMD_ENV}")
