add_library(dock_common STATIC dock_status.c dock_params.c dock_scenario_file.c dock_cli.c)
target_include_directories(dock_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_common PUBLIC PkgConfig::INIH m)
