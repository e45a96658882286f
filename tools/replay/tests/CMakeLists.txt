# dock-replay's tests: real Cyclone DDS on loopback (CYCLONEDDS_URI empty: every process takes its
# built-in loopback-only config), domains 206-208 (their own: no other test uses them); h5py
# (python3-h5py, scripts/packages/recording.txt) reads the recordings independently.
set(REPLAY_BIN ${CMAKE_BINARY_DIR}/bin)
set(REPLAY_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
function(replay_add_test name domain timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;replay" ENVIRONMENT "CYCLONEDDS_URI=")
endfunction()

replay_add_test(replay_impedance_fresh_recording_0_mismatches 206 240
                sh ${HERE}/replay_fresh.sh ${REPLAY_BIN} ${REPLAY_WORK}/impedance 206 dock-impedance)
replay_add_test(replay_latch_monitor_fresh_recording_0_mismatches 207 240
                sh ${HERE}/replay_fresh.sh ${REPLAY_BIN} ${REPLAY_WORK}/monitor 207 dock-latch-monitor)
replay_add_test(replay_other_k_f_names_first_differing_step 208 300
                sh ${HERE}/replay_kf.sh ${REPLAY_BIN} ${REPLAY_WORK}/kf 208)
# bad input: exit 2 with one line naming it, before any DDS participant exists (no domain)
set(EXPECT_EXIT sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh --stderr-lines 1)
add_test(NAME replay_missing_recording_exits_2
         COMMAND ${EXPECT_EXIT} 2 "dock-replay: .*/nonexistent/recording.h5: cannot read it: No such file or directory$"
                 $<TARGET_FILE:dock-replay> ${REPLAY_WORK}/nonexistent --role dock-impedance)
add_test(NAME replay_unknown_role_exits_2
         COMMAND ${EXPECT_EXIT} 2 "dock-replay: --role 'dock-plant': unknown role"
                 $<TARGET_FILE:dock-replay> ${REPLAY_WORK} --role dock-plant)
add_test(NAME replay_recording_without_the_role_table_exits_2
         COMMAND sh ${HERE}/replay_bad_file.sh $<TARGET_FILE:dock-replay> ${REPLAY_WORK}/bad_file)
set_tests_properties(replay_missing_recording_exits_2 replay_unknown_role_exits_2
                     replay_recording_without_the_role_table_exits_2 PROPERTIES TIMEOUT 20 LABELS replay
                     ENVIRONMENT "CYCLONEDDS_URI=")
