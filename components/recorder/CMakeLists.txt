# The recorder: a component with no library of its own; it writes trajectory.csv and summary.json
# with runfiles/dock_output.h, the code dock-sim uses, and recording.h5 with libhdf5 (h5_record.c)
# (tests: tests/dds/late_recorder.sh, tests/deploy/recorder_bad_end.sh, tests/dds/check_recording_h5.py).
find_package(HDF5 REQUIRED COMPONENTS C HL)
# The one IDL-to-HDF5 type map (h5_types.h): the recorder writes with it, dock-replay and
# dock-console read with it, each table checked (rank, columns) before a read
add_library(dock_h5_types STATIC h5_types.c)
target_include_directories(dock_h5_types PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(dock_h5_types PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(dock_h5_types PUBLIC dock_idl_fields dock_common ${HDF5_C_LIBRARIES})
# recording.h5 alone (written here, read back by dock-replay, tools/replay/)
add_library(dock_h5_record STATIC h5_record.c)
target_include_directories(dock_h5_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(dock_h5_record PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(dock_h5_record PUBLIC dock_h5_types dock_node dock_idl_fields ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
# The recorder's file policy (rec_policy.h): the run folder's predecessor and the decision on it,
# resume and row k verified, gaps, how the run ended; no DDS, unit-tested beside it
add_library(dock_rec_policy STATIC rec_policy.c)
target_include_directories(dock_rec_policy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_rec_policy PUBLIC dock_common PkgConfig::CJSON)
add_executable(test_rec_policy test_rec_policy.c)
target_link_libraries(test_rec_policy PRIVATE dock_rec_policy PkgConfig::CUNIT)
target_include_directories(test_rec_policy PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME recorder_policy_unit COMMAND test_rec_policy ${CMAKE_CURRENT_BINARY_DIR}/rec_policy_unit)
set_tests_properties(recorder_policy_unit PROPERTIES TIMEOUT 30)
add_library(dock_recorder_node STATIC dock_recorder_node.c rx_log.c)
target_include_directories(dock_recorder_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(dock_recorder_node PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(dock_recorder_node PUBLIC dock_rec_policy dock_h5_record dock_node dock_output dock_plant_msg dock_latch_msg
                      dock_gnc_msg)
add_executable(dock-recorder dock_recorder_main.c)
target_link_libraries(dock-recorder PRIVATE dock_recorder_node)

# A resuming recorder refuses a predecessor's recording.h5 whose table has rank 2 (one line, exit 2,
# the files unchanged): real Cyclone DDS on loopback, domain 128 (its own)
add_test(NAME recorder_resume_rank2_table_refused_exit_2
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/resume_bad_table.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_CURRENT_BINARY_DIR}/resume_bad_table 128)
set_tests_properties(recorder_resume_rank2_table_refused_exit_2 PROPERTIES TIMEOUT 90 LABELS dds
                     ENVIRONMENT "CYCLONEDDS_URI=;DOCK_TEST_DOMAIN=128")
