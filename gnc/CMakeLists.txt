add_library(dock_gnc STATIC dock_design.c approach_guidance.c)
target_include_directories(dock_gnc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_gnc PUBLIC dock_common m)

# The planner's analysis as a report: table or --json.
add_executable(dock-design dock_design_main.c)
# dock_explore (explore/) links dock_sim, which links dock_gnc: only the executable links it, no library cycle.
target_link_libraries(dock-design PRIVATE dock_gnc dock_explore PkgConfig::CJSON)

# The GNC node (unit tests: tests/design, tests/core; of the node: tests/dds).
if(DOCK_WITH_DDS)
  add_library(dock_gnc_node STATIC dock_gnc_node.c)
  # plan = refine flies the simulation-verified velocity: dock_refine (explore/) runs the search
  target_include_directories(dock_gnc_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_gnc_node PUBLIC dock_node dock_gnc dock_explore)
  add_executable(dock-gnc dock_gnc_main.c)
  target_link_libraries(dock-gnc PRIVATE dock_gnc_node)
endif()
