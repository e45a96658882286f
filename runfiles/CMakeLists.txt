# The run files: trajectory.csv and summary.json (with the limits and warnings judged on the run's
# loads), and the state of a run's folder. Written alike by dock-sim (the in-process run, sim/) and
# dock-recorder (the DDS stack's run, components/recorder/), so neither owns them: they link this,
# not each other. The run's rows, events and result are declared here (dock_run_result.h).
add_library(dock_output STATIC dock_output.c dock_limits.c dock_warnings.c)
target_include_directories(dock_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_output PUBLIC dock_plant_sensors dock_plant dock_latch_monitor dock_common PkgConfig::CJSON)
dock_export_library(dock_output output dock_output.h dock_run_result.h dock_limits.h dock_warnings.h)
