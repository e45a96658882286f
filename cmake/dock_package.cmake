# Install rules of the programs and their data, the CMake package and pkg-config files, and the
# Debian packages (CPack DEB): impact-docking (programs, configs, scenarios, units) and
# impact-docking-dev (headers, static libraries, CMake and pkg-config files).
# Layout and why: docs/decisions.md, "Install layout".
include(CMakePackageConfigHelpers)

# ---- programs: bin/, found by each other and their data relative to bin/ (common/dock_paths.h)
set(DOCK_PROGRAMS dock-sim dock-design dock-explore dock-explore-mpi dock-launch dock-plant dock-gnc dock-impedance
                  dock-latch-monitor dock-recorder dock-doctor dock-qos-table dock-console
                  dock-echo dock-conformance dock-replay dock-keystore)
set(DOCK_INSTALLED_PROGRAMS "")
foreach(p IN LISTS DOCK_PROGRAMS)
  if(TARGET ${p})
    list(APPEND DOCK_INSTALLED_PROGRAMS ${p})
  endif()
endforeach()
foreach(p IN LISTS DOCK_INSTALLED_PROGRAMS)
  set(comp runtime)
  if(p STREQUAL "dock-explore-mpi")
    set(comp mpi) # its own package: Open MPI is not needed on a host (cmake/dock_deb.cmake)
  endif()
  get_target_property(script ${p} DOCK_SCRIPT)
  if(script)
    install(PROGRAMS ${script} DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${comp}) # a Python program
  else()
    install(TARGETS ${p} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${comp})
  endif()
endforeach()
# ---- their man pages, from their --help (help2man at build time)
include(cmake/dock_man.cmake)

# ---- data: share/impact_docking/ (configs, the avionics role files, scenarios)
install(FILES deploy/cyclonedds-loopback.xml deploy/cyclonedds-avionics.xml deploy/cyclonedds-shm.xml deploy/iox-roudi.toml
        DESTINATION ${DOCK_INSTALL_DATADIR} COMPONENT runtime)
file(GLOB DOCK_ROLE_CONFIGS ${PROJECT_SOURCE_DIR}/deploy/avionics/cyclonedds-*.xml)
install(FILES ${DOCK_ROLE_CONFIGS} deploy/avionics/roles.txt deploy/avionics/systemd/dock.env.example
        DESTINATION ${DOCK_INSTALL_DATADIR}/avionics COMPONENT runtime)
# what dock-keystore signs: the governance and the grants. Never a key or a certificate: the CA
# and the keystores are made where they are used (test security_keystore_ca_apart_never_installed)
install(FILES deploy/security/governance.xml deploy/security/grants.txt
        DESTINATION ${DOCK_INSTALL_DATADIR}/security COMPONENT runtime)
file(GLOB DOCK_SCENARIOS ${PROJECT_SOURCE_DIR}/scenarios/*.ini)
install(FILES ${DOCK_SCENARIOS} DESTINATION ${DOCK_INSTALL_DATADIR}/scenarios COMPONENT runtime)

# ---- systemd units: the one place with absolute paths (systemd has no relative ones), filled in
# from the configured prefix; host settings in SYSCONFDIR/impact_docking (/etc/impact_docking for /usr).
# Debian 12 puts packaged units in /lib/systemd/system: the package build passes that.
set(DOCK_INSTALL_SYSTEMDUNITDIR "${CMAKE_INSTALL_LIBDIR}/systemd/system" CACHE STRING
    "Where the systemd units go (relative: under the prefix)")
set(DOCK_FULL_BINDIR ${CMAKE_INSTALL_FULL_BINDIR})
set(DOCK_FULL_DATADIR ${CMAKE_INSTALL_FULL_DATADIR}/impact_docking)
set(DOCK_SYSCONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/impact_docking)
file(GLOB DOCK_UNIT_TEMPLATES ${PROJECT_SOURCE_DIR}/deploy/avionics/systemd/*.service.in)
foreach(t IN LISTS DOCK_UNIT_TEMPLATES)
  get_filename_component(unit ${t} NAME_WLE)
  configure_file(${t} ${PROJECT_BINARY_DIR}/systemd/${unit} @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/systemd/${unit} DESTINATION ${DOCK_INSTALL_SYSTEMDUNITDIR} COMPONENT runtime)
endforeach()
# one target per host role (gnc, chaser, target, sim), wanting that host's units
file(GLOB DOCK_UNIT_TARGETS ${PROJECT_SOURCE_DIR}/deploy/avionics/systemd/*.target)
install(FILES ${DOCK_UNIT_TARGETS} DESTINATION ${DOCK_INSTALL_SYSTEMDUNITDIR} COMPONENT runtime)
# the units' users, one per role (User=dock-plant, ...): systemd-sysusers creates them from here (at boot; the package's postinst at once)
set(DOCK_INSTALL_SYSUSERSDIR "lib/sysusers.d" CACHE STRING "Where the sysusers.d file goes (relative: under the prefix)")
install(FILES deploy/avionics/systemd/impact-docking.sysusers DESTINATION ${DOCK_INSTALL_SYSUSERSDIR}
        RENAME impact-docking.conf COMPONENT runtime)

# ---- the CMake package (relocatable: paths relative to the config file) and pkg-config
install(EXPORT ImpactDockingTargets NAMESPACE ImpactDocking:: DESTINATION ${DOCK_INSTALL_CMAKEDIR} COMPONENT dev)
configure_package_config_file(cmake/ImpactDockingConfig.cmake.in ${PROJECT_BINARY_DIR}/ImpactDockingConfig.cmake
                              INSTALL_DESTINATION ${DOCK_INSTALL_CMAKEDIR} PATH_VARS DOCK_INSTALL_DATADIR)
# 0.x: a minor version may break the API
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ImpactDockingConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ImpactDockingConfig.cmake ${PROJECT_BINARY_DIR}/ImpactDockingConfigVersion.cmake
        DESTINATION ${DOCK_INSTALL_CMAKEDIR} COMPONENT dev)
file(RELATIVE_PATH DOCK_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" DOCK_PC_TO_PREFIX "${DOCK_PC_TO_PREFIX}")
configure_file(cmake/impact_docking.pc.in ${PROJECT_BINARY_DIR}/impact_docking.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/impact_docking.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

include(cmake/dock_deb.cmake)
