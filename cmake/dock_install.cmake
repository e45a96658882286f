# Install and export of the pure libraries (issue 11): an outside project does
#   find_package(ImpactDocking CONFIG REQUIRED)  and links ImpactDocking::plant, ::sim, ...
# and writes #include <impact_docking/dock_plant.h>. The libraries are static: the -dev package
# carries them, and no runtime library package (with its soname policy) is needed.
include(GNUInstallDirs)
set(DOCK_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/impact_docking)
set(DOCK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/impact_docking)
set(DOCK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ImpactDocking)

# dock_export_library(TARGET NAME HEADER...): TARGET becomes ImpactDocking::NAME, in the tree
# (alias) and installed, with its public headers in include/impact_docking/.
function(dock_export_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(ImpactDocking::${name} ALIAS ${target})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT ImpactDockingTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  if(ARGN)
    install(FILES ${ARGN} DESTINATION ${DOCK_INSTALL_INCLUDEDIR} COMPONENT dev)
  endif()
endfunction()
