# What every DDS node shares: the QoS table, the sample checks, the participant and its
# endpoints, the executor (the loop, waits, signals, liveliness, health, exit statuses), the
# fault watches and the conversions between library structs and IDL samples. No component
# lives here: each node is in its component's folder.
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED) # the identity certificate's validity (dock_credentials.c)
# sd_notify: READY, WATCHDOG and STOPPING to systemd in Type=notify units (dock_sd.c)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(dock_node STATIC dock_answer_gate.c dock_qos.c dock_check.c dock_node.c dock_mw_log.c dock_exec.c dock_convert.c
                             dock_fault.c dock_rt_stats.c dock_rt.c dock_credentials.c dock_sd.c)
target_include_directories(dock_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_node PUBLIC dock_idl dock_common dock_plant_sensors dock_latch_monitor dock_gnc
                      CycloneDDS::ddsc Threads::Threads OpenSSL::Crypto PkgConfig::SYSTEMD)
