# The in-process run (the lockstep contract the DDS stack reproduces), its files, its figures.
# (its files' writers, and the limits and warnings the summary judges, are runfiles/'s: the recorder
# writes the same files)
add_library(dock_run STATIC dock_run.c)
target_include_directories(dock_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_run PUBLIC dock_output dock_plant_sensors dock_impedance dock_latch_monitor dock_gnc)
dock_export_library(dock_run run dock_run.h)

add_library(dock_sim STATIC dock_plot.c dock_gnuplot.c)
target_link_libraries(dock_sim PUBLIC dock_run dock_output)
# ImpactDocking::sim: the in-process run with its files and figures (what dock-sim is made of)
dock_export_library(dock_sim sim dock_gnuplot.h)

add_executable(dock-sim dock_sim_main.c)
target_link_libraries(dock-sim PRIVATE dock_sim dock_gnc_refine)
