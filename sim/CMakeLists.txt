# The in-process run (shared with the DDS processes' lockstep contract) and its outputs.
add_library(dock_sim STATIC dock_run.c dock_output.c dock_plot.c)
target_include_directories(dock_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_sim PUBLIC dock_plant dock_impedance dock_latch_monitor dock_gnc PkgConfig::CJSON)

add_executable(dock-sim dock_sim_main.c)
target_link_libraries(dock-sim PRIVATE dock_sim dock_explore)
