# dock-explore: design-space studies (issue 4). The studies are a library (dock_explore) that links
# dock_sim; the first-latch search (dock_refine) is the planner's, in gnc/; --robust is dock_robust.c.
add_library(dock_explore STATIC dock_explore.c dock_robust.c study_runs.c)
target_include_directories(dock_explore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(dock_explore PUBLIC dock_sim dock_gnc_refine Threads::Threads m)

add_library(dock_explore_util STATIC explore_util.c)
target_include_directories(dock_explore_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_explore_util PUBLIC dock_common)

add_executable(dock-explore dock_explore_main.c)
target_link_libraries(dock-explore PRIVATE dock_explore dock_explore_util PkgConfig::CJSON)

# The same studies across MPI ranks (Open MPI from Debian: libopenmpi-dev openmpi-bin).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  add_executable(dock-explore-mpi dock_explore_main.c)
  target_compile_definitions(dock-explore-mpi PRIVATE DOCK_EXPLORE_MPI)
  target_link_libraries(dock-explore-mpi PRIVATE dock_explore dock_explore_util PkgConfig::CJSON MPI::MPI_C)
else()
  message(STATUS "MPI not found: dock-explore-mpi is not built (install libopenmpi-dev openmpi-bin)")
endif()
