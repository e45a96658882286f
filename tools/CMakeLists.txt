# Tools of the distributed stack, not components: the launcher, the doctor, the QoS table.
add_executable(dock-qos-table dock_qos_table_main.c)
target_link_libraries(dock-qos-table PRIVATE dock_node)

# The launcher finds the loopback config relative to itself: bin/../share/impact_docking/ when
# installed, bin/../share/ in the build tree (this copy); no source path is compiled in.
configure_file(${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml ${CMAKE_BINARY_DIR}/share/cyclonedds-loopback.xml
               COPYONLY)
add_executable(dock-launch dock_launch_main.c dock_compose.c dock_domain_lock.c dock_launch_console.c)
# --composed runs the very components as threads of this process
target_link_libraries(dock-launch PRIVATE dock_sim dock_plant_node dock_gnc_node dock_impedance_node
                      dock_latch_monitor_node dock_recorder_node)

# dock-doctor (issue 6): discovery, matches and mismatches explained; the conformance table.
add_executable(dock-doctor dock_doctor.c dock_doctor_rules.c)
target_link_libraries(dock-doctor PRIVATE dock_node)
add_subdirectory(replay)
