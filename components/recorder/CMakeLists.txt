# The recorder: a component with no library of its own; it writes trajectory.csv and summary.json
# with sim/dock_output.h, the code dock-sim uses, and recording.h5 with libhdf5 (h5_record.c)
# (tests: tests/dds/late_recorder.sh, tests/deploy/recorder_bad_end.sh, tests/dds/check_recording_h5.py).
find_package(HDF5 REQUIRED COMPONENTS C HL)
add_library(dock_recorder_node STATIC dock_recorder_node.c rx_log.c h5_record.c)
target_include_directories(dock_recorder_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(dock_recorder_node PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(dock_recorder_node PUBLIC dock_node dock_output dock_idl_fields ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
add_executable(dock-recorder dock_recorder_main.c)
target_link_libraries(dock-recorder PRIVATE dock_recorder_node)
