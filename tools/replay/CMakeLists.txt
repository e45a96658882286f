# dock-replay (issue 12, item 4): replays a recording's inputs of one role to a live component of
# that role in lockstep and compares its answers with the recorded ones (docs/recording.md). A tool,
# like dock-console: it reads recording.h5 with the recorder's own row types (h5_record.h) and joins
# DDS with the node framework (dds/dock_node.h) in the plant's and GNC's place.
add_executable(dock-replay dock_replay_main.c replay_compare.c)
target_link_libraries(dock-replay PRIVATE dock_h5_record dock_gnc_node dock_node dock_idl_fields)

add_subdirectory(tests)
