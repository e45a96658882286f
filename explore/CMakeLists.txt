# dock-explore: design-space studies. The search library (dock_explore: ranges, dispersions, PRNG,
# parallel map) links dock_sim; the first-latch search (dock_refine) is the planner's, in gnc/;
# --robust is dock_robust.c.
add_library(dock_explore STATIC dock_explore.c dock_robust.c study_runs.c)
target_include_directories(dock_explore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(dock_explore PUBLIC dock_sim dock_gnc_refine Threads::Threads m)

add_library(dock_explore_util STATIC explore_util.c)
target_include_directories(dock_explore_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_explore_util PUBLIC dock_common)

# The table of studies (study.h): one file per study in studies/, each a pure run and a write;
# adding a study is its file there and its row in study_table.c.
file(GLOB DOCK_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studies/*.c)
add_library(dock_explore_studies STATIC study_table.c study_output.c study_parse.c study_compute.c study_prob.c ${DOCK_STUDY_SOURCES})
target_link_libraries(dock_explore_studies PUBLIC dock_explore dock_explore_util PkgConfig::CJSON)

add_executable(dock-explore dock_explore_main.c explore_solo.c)
target_link_libraries(dock-explore PRIVATE dock_explore_studies)

# The same studies across MPI ranks (Open MPI from Debian: libopenmpi-dev openmpi-bin): the same
# driver with the MPI exchange (explore_mpi.c).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  add_executable(dock-explore-mpi dock_explore_main.c explore_mpi.c)
  target_link_libraries(dock-explore-mpi PRIVATE dock_explore_studies MPI::MPI_C)
else()
  message(STATUS "MPI not found: dock-explore-mpi is not built (install libopenmpi-dev openmpi-bin)")
endif()
