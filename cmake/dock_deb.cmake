# The Debian packages (cpack -G DEB in the build tree; tests/install/package.sh builds them
# configured with prefix /usr and units in /lib/systemd/system, as Debian 12 wants).
set(DOCK_PACKAGE_MAINTAINER "Impact docking developers <impact-docking@example.org>" CACHE STRING
    "Maintainer field of the Debian packages (a placeholder until the project names one)")

# Debian wants a copyright file and a changelog (gzip -9n: reproducible) in each package's doc dir.
string(TIMESTAMP DOCK_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
foreach(pkg impact-docking impact-docking-dev impact-docking-mpi)
  if(pkg STREQUAL "impact-docking-mpi" AND NOT TARGET dock-explore-mpi)
    continue()
  endif()
  set(dir ${PROJECT_BINARY_DIR}/debian-doc/${pkg})
  file(WRITE ${dir}/changelog
       "${pkg} (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
       "  * Built with CPack; the project's history is its git log.\n\n"
       " -- ${DOCK_PACKAGE_MAINTAINER}  ${DOCK_CHANGELOG_DATE}\n")
  execute_process(COMMAND gzip -9nf ${dir}/changelog RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    set(comp runtime)
    if(pkg STREQUAL "impact-docking-dev")
      set(comp dev)
    elseif(pkg STREQUAL "impact-docking-mpi")
      set(comp mpi)
    endif()
    install(FILES ${PROJECT_SOURCE_DIR}/deploy/debian/copyright ${dir}/changelog.gz
            DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg} COMPONENT ${comp})
  endif()
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME impact-docking)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${DOCK_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${DOCK_PACKAGE_MAINTAINER}")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# absolute destinations (the units' /lib/systemd/system) go under the staging root, never the host's
set(CPACK_SET_DESTDIR ON)
set(CPACK_STRIP_FILES ON)
# the runtime package's library dependencies come from dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME impact-docking)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# dock-conformance is a Python program that reads recording.h5, dock-keystore a shell one that
# drives openssl (the libraries come from shlibdeps)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "python3, python3-h5py, openssl")
# dock-sim --plot and dock-launch (unless --no-plot) render the figures with gnuplot
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot")
# the postinst creates the units' users, one per role (systemd-sysusers); 0755 in the control archive
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# one string (separate arguments would make a list, joined with ';'): synopsis, then the long text
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "robotic impact docking: simulator, DDS components and tools
The in-process simulator (dock-sim), the planner (dock-design), the
design-space explorer, the Cyclone DDS components (dock-plant, dock-gnc,
dock-impedance, dock-latch-monitor, dock-recorder), the launcher, dock-doctor,
dock-echo, dock-replay, dock-console, the conformance kit, dock-keystore, the IDL, their configurations, the reference scenarios and the systemd units of the
avionics deployment.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME impact-docking-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# the static libraries need inih and cJSON at link time; the CMake config finds them with pkg-config
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libinih-dev, libcjson-dev, pkgconf | pkg-config")
set(CPACK_COMPONENT_DEV_DESCRIPTION "robotic impact docking: static libraries and headers
The plant, impedance controller, latch monitor, planner and in-process run
as static C libraries, with their headers (impact_docking/), a CMake package
(ImpactDocking) and a pkg-config file (impact_docking).")
# dock-explore-mpi has a package of its own, so that no host needs Open MPI for the stack
if(TARGET dock-explore-mpi)
  list(APPEND CPACK_COMPONENTS_ALL mpi)
  set(CPACK_DEBIAN_MPI_PACKAGE_NAME impact-docking-mpi)
  set(CPACK_DEBIAN_MPI_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_MPI_PACKAGE_RECOMMENDS "openmpi-bin")
  set(CPACK_COMPONENT_MPI_DESCRIPTION "robotic impact docking: design-space studies across MPI ranks
dock-explore-mpi runs the studies of dock-explore (fig6, fig4, map,
montecarlo) across the ranks of an Open MPI job, with results byte-identical
to dock-explore's.")
endif()
include(CPack)
