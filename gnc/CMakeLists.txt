add_library(dock_gnc STATIC dock_design.c approach_guidance.c)
target_include_directories(dock_gnc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_gnc PUBLIC dock_common m)

# The planner's analysis as a report: table or --json.
add_executable(dock-design dock_design_main.c)
# dock_explore (explore/) links dock_sim, which links dock_gnc: only the executable links it, no library cycle.
target_link_libraries(dock-design PRIVATE dock_gnc dock_explore PkgConfig::CJSON)
