# The DDS processes: thin nodes that map the docking topics to the library calls.

# Infrastructure every node shares (QoS table, flags, config, participant, health).
add_library(dock_node STATIC dock_qos.c dock_node.c dock_scenario_text.c)
target_include_directories(dock_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_node PUBLIC dock_idl dock_common CycloneDDS::ddsc)

add_executable(dock-qos-table dock_qos_table_main.c)
target_link_libraries(dock-qos-table PRIVATE dock_node)

# Library structs <-> IDL samples, and the plant's real-time statistics.
add_library(dock_dds_glue STATIC dock_convert.c dock_rt_stats.c)
target_link_libraries(dock_dds_glue PUBLIC dock_node dock_sim)

foreach(node plant gnc impedance latch-monitor recorder)
  string(REPLACE "-" "_" src ${node})
  add_executable(dock-${node} dock_${src}_main.c)
  target_link_libraries(dock-${node} PRIVATE dock_dds_glue)
endforeach()

# The launcher finds the loopback config beside its build tree (share/) or in the sources.
configure_file(${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml ${CMAKE_BINARY_DIR}/share/cyclonedds-loopback.xml
               COPYONLY)
add_executable(dock-launch dock_launch_main.c)
target_link_libraries(dock-launch PRIVATE dock_node dock_sim)
target_compile_definitions(dock-launch PRIVATE DOCK_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
