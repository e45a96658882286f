# dock-console's tests (issue 13): real Cyclone DDS on loopback (CYCLONEDDS_URI empty: every process
# takes its built-in loopback-only config), the HTTP server on 127.0.0.1 only, ports 18090-18099,
# domains 225-229 (their own: tests/*/CMakeLists.txt use none of them). A missing tool fails; Debian's
# /usr/bin/python3 has h5py (scripts/packages/recording.txt), as tests/dds uses it.
add_executable(check_dictionary check_dictionary.c)
target_link_libraries(check_dictionary PRIVATE dock_idl_fields dock_node PkgConfig::CJSON)
set_target_properties(check_dictionary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(CONSOLE_BIN ${CMAKE_BINARY_DIR}/bin)
set(CONSOLE_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
function(console_add_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;console" ENVIRONMENT "CYCLONEDDS_URI=")
endfunction()

console_add_test(console_dictionary_has_every_idl_field_and_no_writer 60
                 sh ${HERE}/console_readonly.sh ${CONSOLE_BIN} ${CMAKE_BINARY_DIR}/tests ${CONSOLE_WORK}/readonly 226 18094)
console_add_test(console_history_of_the_run_equals_the_recording 180
                 /usr/bin/python3 ${HERE}/console_history.py live ${CONSOLE_BIN} ${CONSOLE_WORK}/history 227 18095)
console_add_test(console_history_of_a_finished_recording 180
                 /usr/bin/python3 ${HERE}/console_history.py recording ${CONSOLE_BIN} ${CONSOLE_WORK}/recording 228 18096)
console_add_test(console_browser_shows_the_run_live 240
                 sh ${HERE}/console_browser.sh ${CONSOLE_BIN} ${CONSOLE_WORK}/browser 229 18097)
console_add_test(console_browser_shows_the_lockstep_run_live 240
                 sh ${HERE}/console_browser.sh ${CONSOLE_BIN} ${CONSOLE_WORK}/browser_lockstep 221 18099 lockstep)
console_add_test(console_secure_reads_the_secured_stack 240
                 sh ${HERE}/console_secure.sh ${CMAKE_SOURCE_DIR} ${CONSOLE_BIN} ${CONSOLE_WORK}/secure 225 18098)
# issue 28, item 6: the Host check, the security headers, held connections (domain 136, port 18136)
console_add_test(console_refuses_foreign_host_serves_new_client_past_held_connections 120
                 /usr/bin/python3 ${HERE}/console_hardened.py ${CONSOLE_BIN} ${CONSOLE_WORK}/hardened 136 18136)
# --recording with a table of rank 2 (components/recorder/h5_types.h checks it before the read): one
# line naming the file, the table and its rank, exit 2; it joins no domain, listens nowhere
add_test(NAME console_recording_rank2_table_exits_2
         COMMAND sh ${CMAKE_SOURCE_DIR}/components/recorder/tests/bad_table_exit.sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh
                 ${CONSOLE_WORK}/rank2 PlantTruth rank2
                 "dock-console: --recording: .*/rank2/recording.h5: the table PlantTruth has rank 2, not 1"
                 $<TARGET_FILE:dock-console> --recording ${CONSOLE_WORK}/rank2 --listen 127.0.0.1:18091)
set_tests_properties(console_recording_rank2_table_exits_2 PROPERTIES TIMEOUT 30 LABELS console ENVIRONMENT "CYCLONEDDS_URI=")
