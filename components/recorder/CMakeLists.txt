# The recorder: a component with no library of its own; it writes with sim/dock_output.h, the
# code dock-sim uses (tests: tests/dds/late_recorder.sh, tests/deploy/recorder_bad_end.sh).
add_library(dock_recorder_node STATIC dock_recorder_node.c rx_log.c)
target_include_directories(dock_recorder_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_recorder_node PUBLIC dock_node dock_output)
add_executable(dock-recorder dock_recorder_main.c)
target_link_libraries(dock-recorder PRIVATE dock_recorder_node)
