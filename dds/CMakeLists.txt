# The DDS processes: thin nodes that map the docking topics to the library calls.

# Infrastructure every node shares (QoS table, flags, config, participant, health).
# Fault reports (dock_fault_topic.idl): their own small type library, like dock_idl.
idlc_generate(TARGET dock_fault_idl_gen FILES dock_fault_topic.idl DEFAULT_EXTENSIBILITY final)
add_library(dock_fault_idl STATIC ${CMAKE_CURRENT_BINARY_DIR}/dock_fault_topic.c)
add_dependencies(dock_fault_idl dock_fault_idl_gen)
target_include_directories(dock_fault_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dock_fault_idl PUBLIC CycloneDDS::ddsc)
target_compile_options(dock_fault_idl PRIVATE -Wno-error -Wno-shadow -Wno-strict-prototypes)

add_library(dock_node STATIC dock_qos.c dock_node.c dock_scenario_text.c)
target_include_directories(dock_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_node PUBLIC dock_idl dock_fault_idl dock_common CycloneDDS::ddsc)

add_executable(dock-qos-table dock_qos_table_main.c)
target_link_libraries(dock-qos-table PRIVATE dock_node)

# Library structs <-> IDL samples, and the plant's real-time statistics.
add_library(dock_dds_glue STATIC dock_convert.c dock_rt_stats.c dock_fault.c)
target_link_libraries(dock_dds_glue PUBLIC dock_node dock_sim)

foreach(node plant gnc impedance latch-monitor recorder)
  string(REPLACE "-" "_" src ${node})
  add_executable(dock-${node} dock_${src}_main.c)
  target_link_libraries(dock-${node} PRIVATE dock_dds_glue)
endforeach()
target_link_libraries(dock-gnc PRIVATE dock_explore) # plan = refine: the simulation-verified velocity

# The launcher finds the loopback config beside its build tree (share/) or in the sources.
configure_file(${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml ${CMAKE_BINARY_DIR}/share/cyclonedds-loopback.xml
               COPYONLY)
add_executable(dock-launch dock_launch_main.c)
target_link_libraries(dock-launch PRIVATE dock_node dock_sim)
target_compile_definitions(dock-launch PRIVATE DOCK_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")

# dock-doctor (issue 6): discovery, matches and mismatches explained; the conformance table.
add_executable(dock-doctor dock_doctor.c dock_doctor_rules.c)
target_link_libraries(dock-doctor PRIVATE dock_node)
