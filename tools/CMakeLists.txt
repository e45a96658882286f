# Tools of the distributed stack, not components: the launcher, the doctor, the QoS table.
add_executable(dock-qos-table dock_qos_table_main.c)
target_link_libraries(dock-qos-table PRIVATE dock_node)

# The launcher finds the loopback config relative to itself: bin/../share/impact_docking/ when
# installed, bin/../share/ in the build tree (this copy); no source path is compiled in.
configure_file(${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml ${CMAKE_BINARY_DIR}/share/cyclonedds-loopback.xml
               COPYONLY)
add_executable(dock-launch dock_launch_main.c dock_compose.c dock_domain_lock.c dock_launch_console.c)
# --composed runs the very components as threads of this process
target_link_libraries(dock-launch PRIVATE dock_node dock_sim dock_plant_node dock_gnc_node dock_impedance_node
                      dock_latch_monitor_node dock_recorder_node)

# dock-echo (issue 12, item 3): the samples of named topics as JSON lines, read-only.
add_executable(dock-echo dock_echo_main.c)
target_link_libraries(dock-echo PRIVATE dock_node dock_idl_json)

# dock-conformance (issue 14): a candidate in one role against the reference stack, a JUnit report.
# A Python program (it only drives the others and reads their files): copied into bin/ at build.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/bin/dock-conformance
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/dock_conformance.py
                           ${CMAKE_BINARY_DIR}/bin/dock-conformance
                   COMMAND chmod 755 ${CMAKE_BINARY_DIR}/bin/dock-conformance
                   DEPENDS dock_conformance.py COMMENT "dock-conformance")
# Its reading of RTPS captures (also the interop wire test's): share/python/ in the tree,
# share/impact_docking/python/ installed, found beside the program's own place.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/share/python/dock_wire.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/dock_wire.py
                           ${CMAKE_BINARY_DIR}/share/python/dock_wire.py
                   DEPENDS dock_wire.py COMMENT "dock_wire.py")
add_custom_target(dock-conformance ALL DEPENDS ${CMAKE_BINARY_DIR}/bin/dock-conformance
                  ${CMAKE_BINARY_DIR}/share/python/dock_wire.py)
set_target_properties(dock-conformance PROPERTIES DOCK_SCRIPT ${CMAKE_BINARY_DIR}/bin/dock-conformance)
install(FILES dock_wire.py DESTINATION ${DOCK_INSTALL_DATADIR}/python COMPONENT runtime)

# dock-keystore (issue 11, item 5): the DDS Security material of a deployment (a CA kept apart,
# one keystore per host, one folder per role). A POSIX sh program (openssl does the work): copied
# into bin/ at build, with the data it reads in bin/../share/ as installed in share/impact_docking/.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/bin/dock-keystore
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/dock_keystore.sh
                           ${CMAKE_BINARY_DIR}/bin/dock-keystore
                   COMMAND chmod 755 ${CMAKE_BINARY_DIR}/bin/dock-keystore
                   DEPENDS dock_keystore.sh COMMENT "dock-keystore")
add_custom_target(dock-keystore ALL DEPENDS ${CMAKE_BINARY_DIR}/bin/dock-keystore)
set_target_properties(dock-keystore PROPERTIES DOCK_SCRIPT ${CMAKE_BINARY_DIR}/bin/dock-keystore)
# its --version is dock-launch's (help2man asks it for the man page)
add_dependencies(dock-keystore dock-launch)
foreach(f security/governance.xml security/grants.txt avionics/roles.txt avionics/cyclonedds-gnc.xml
          avionics/cyclonedds-chaser.xml avionics/cyclonedds-target.xml avionics/cyclonedds-sim.xml)
  configure_file(${PROJECT_SOURCE_DIR}/deploy/${f} ${CMAKE_BINARY_DIR}/share/${f} COPYONLY)
endforeach()

# dock-doctor (issue 6): discovery, matches and mismatches explained; the conformance table.
add_executable(dock-doctor dock_doctor.c dock_doctor_rules.c)
target_link_libraries(dock-doctor PRIVATE dock_node)
add_subdirectory(replay)
