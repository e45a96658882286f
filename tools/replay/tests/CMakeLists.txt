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
# a table that is not the type map's (components/recorder/h5_types.h): one line naming the file, the
# table and what differs, exit 2, before any read (rank 2: its extent was read into one integer)
set(BAD_TABLE sh ${CMAKE_SOURCE_DIR}/components/recorder/tests/bad_table_exit.sh ${CMAKE_SOURCE_DIR}/tests/expect_exit.sh)
add_test(NAME replay_rank2_table_exits_2
         COMMAND ${BAD_TABLE} ${REPLAY_WORK}/rank2 ProbeSensor rank2
                 "dock-replay: .*/rank2/recording.h5: the table ProbeSensor has rank 2, not 1"
                 $<TARGET_FILE:dock-replay> ${REPLAY_WORK}/rank2 --role dock-impedance)
add_test(NAME replay_float_stamp_column_exits_2
         COMMAND ${BAD_TABLE} ${REPLAY_WORK}/float_src_ns ProbeSensor float_src_ns
                 "dock-replay: .*/recording.h5: the table ProbeSensor is not the type map's: column src_ns is a float, the map says an integer$"
                 $<TARGET_FILE:dock-replay> ${REPLAY_WORK}/float_src_ns --role dock-impedance)
set_tests_properties(replay_rank2_table_exits_2 replay_float_stamp_column_exits_2 PROPERTIES TIMEOUT 30 LABELS replay
                     ENVIRONMENT "CYCLONEDDS_URI=")
