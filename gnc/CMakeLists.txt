add_library(dock_gnc STATIC dock_design.c dock_guidance.c)
target_include_directories(dock_gnc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_gnc PUBLIC dock_common m)
dock_export_library(dock_gnc gnc dock_design.h dock_guidance.h)

# plan = refine: the simulation-verified velocity (the in-process run, not the explorer).
add_library(dock_gnc_refine STATIC dock_refine.c)
target_link_libraries(dock_gnc_refine PUBLIC dock_gnc dock_run)

# The planner's analysis as a report: table or --json.
add_executable(dock-design dock_design_main.c dock_design_report.c)
# --robust (explore/dock_robust.c) runs Monte Carlo on the explorer: only this tool links it.
target_link_libraries(dock-design PRIVATE dock_gnc dock_explore PkgConfig::CJSON)

# The GNC node (unit tests: tests/design, tests/core; of the node: tests/dds).
if(DOCK_WITH_DDS)
  # the GNC's messages: the design as an ApproachPlan
  add_library(dock_gnc_msg STATIC dock_gnc_msg.c)
  target_include_directories(dock_gnc_msg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dock_gnc_msg PUBLIC dock_idl dock_gnc)
  add_library(dock_gnc_node STATIC dock_gnc_node.c)
  # plan = refine flies the simulation-verified velocity (dock_refine.c, beside the planner)
  target_include_directories(dock_gnc_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_gnc_node PUBLIC dock_node dock_gnc dock_gnc_refine dock_gnc_msg dock_latch_msg)
  add_executable(dock-gnc dock_gnc_main.c)
  target_link_libraries(dock-gnc PRIVATE dock_gnc_node)
endif()
