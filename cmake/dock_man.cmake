# Man pages (issue 11, item 4): generated at build time by help2man from each program's --help
# and --version, so they can never disagree with the program; gzip -9n (reproducible, as Debian
# wants them), installed to share/man/man1 with the program's own package component.
find_program(DOCK_HELP2MAN help2man REQUIRED) # scripts/packages/package.txt
find_program(DOCK_GZIP gzip REQUIRED)
# the NAME line of each page (help2man --name)
set(DOCK_MAN_NAME_dock-sim "in-process simulation of a robotic impact docking")
set(DOCK_MAN_NAME_dock-design "plan a docking: effective masses, impact velocity, impedance gains")
set(DOCK_MAN_NAME_dock-explore "design-space studies of the docking (figures, maps, Monte Carlo)")
set(DOCK_MAN_NAME_dock-explore-mpi "the design-space studies of dock-explore across MPI ranks")
set(DOCK_MAN_NAME_dock-launch "run the five docking components over Cyclone DDS on this machine")
set(DOCK_MAN_NAME_dock-plant "the docking plant as a Cyclone DDS component")
set(DOCK_MAN_NAME_dock-gnc "the approach planner and guidance as a Cyclone DDS component")
set(DOCK_MAN_NAME_dock-impedance "the impedance controller as a Cyclone DDS component")
set(DOCK_MAN_NAME_dock-latch-monitor "the latch monitor and fault reporter as a Cyclone DDS component")
set(DOCK_MAN_NAME_dock-recorder "record a docking run received over Cyclone DDS")
set(DOCK_MAN_NAME_dock-doctor "explain the discovery and matching of the docking components")
set(DOCK_MAN_NAME_dock-qos-table "print the QoS table of the docking topics")
set(DOCK_MAN_NAME_dock-console "a read-only live mission console (Open MCT) of a running docking")
set(DOCK_MAN_NAME_dock-echo "print the samples of docking topics as JSON lines as they arrive")
set(DOCK_MAN_NAME_dock-conformance "check a candidate in one role of the docking stack (JUnit report)")
set(DOCK_MAN_NAME_dock-replay "regression-test a component by replaying a recording to it over Cyclone DDS")
set(DOCK_MAN_DIR ${PROJECT_BINARY_DIR}/man/man1)
set(DOCK_MAN_PAGES "")
foreach(p IN LISTS DOCK_INSTALLED_PROGRAMS)
  if(NOT DEFINED DOCK_MAN_NAME_${p})
    message(FATAL_ERROR "cmake/dock_man.cmake: no DOCK_MAN_NAME_${p} for the man page of ${p}")
  endif()
  set(page ${DOCK_MAN_DIR}/${p}.1)
  get_target_property(script ${p} DOCK_SCRIPT)
  set(exe $<TARGET_FILE:${p}>)
  set(deps ${p})
  if(script)
    set(exe ${script})
    list(APPEND deps ${script}) # a file-level dependency: a custom target alone gives none
  endif()
  add_custom_command(OUTPUT ${page}.gz
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${DOCK_MAN_DIR}
                     COMMAND ${DOCK_HELP2MAN} --no-info --name=${DOCK_MAN_NAME_${p}} --output=${page} ${exe}
                     COMMAND ${DOCK_GZIP} -9nf ${page}
                     DEPENDS ${deps} COMMENT "man page of ${p} (help2man)" VERBATIM)
  list(APPEND DOCK_MAN_PAGES ${page}.gz)
  set(comp runtime)
  if(p STREQUAL "dock-explore-mpi")
    set(comp mpi)
  endif()
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ${comp})
endforeach()
add_custom_target(dock_man_pages ALL DEPENDS ${DOCK_MAN_PAGES})
