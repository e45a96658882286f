# The framework every DDS node runs in: the QoS table, the sample checks of every IDL field, the
# participant and its endpoints, the start gates, the executor (the loop, waits, signals,
# liveliness, health, exit statuses) and the fault watches. It knows no component: it links only
# the IDL, common/ and Cyclone (test framework_knows_no_component); each node is in its
# component's folder.
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED) # the identity certificate's validity (dock_credentials.c)
# sd_notify: READY, WATCHDOG and STOPPING to systemd in Type=notify units (dock_sd.c)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
# The executor's decisions: pure C, no DDS (dock_exec_core.h)
add_library(dock_exec_core STATIC dock_exec_core.c)
target_include_directories(dock_exec_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The latest ComponentHealth of each writer: pure C, no DDS call (dock_health_ledger.h)
add_library(dock_health_ledger STATIC dock_health_ledger.c)
target_include_directories(dock_health_ledger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_health_ledger PUBLIC dock_idl dock_common)
# in the order of a node's life: log and options, participant, endpoints, health, gates, checks,
# the executor (program, what a component asks of it, start, loop, inputs, role binding), fault watches, real time, systemd
add_library(dock_node STATIC dock_log.c dock_mw_log.c dock_qos.c dock_options.c dock_node_flags.c dock_credentials.c
                             dock_participant.c dock_endpoints.c dock_health.c dock_answer_gate.c dock_gates.c dock_check.c
                             dock_exec_main.c dock_exec_access.c dock_exec_start.c dock_exec_loop.c dock_exec_input.c
                             dock_exec_bind.c
                             dock_fault.c dock_rt_stats.c dock_rt.c dock_sd.c)
target_include_directories(dock_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_node PUBLIC dock_exec_core dock_health_ledger dock_idl dock_common
                      CycloneDDS::ddsc Threads::Threads OpenSSL::Crypto PkgConfig::SYSTEMD)

# The executor's decisions, tested without DDS (dock_exec_core.h)
add_executable(test_dock_exec_core test_dock_exec_core.c)
target_link_libraries(test_dock_exec_core PRIVATE dock_exec_core dock_common PkgConfig::CUNIT)
target_include_directories(test_dock_exec_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME exec_core_unit COMMAND test_dock_exec_core)
add_executable(test_dock_health_ledger test_dock_health_ledger.c)
target_link_libraries(test_dock_health_ledger PRIVATE dock_health_ledger PkgConfig::CUNIT)
target_include_directories(test_dock_health_ledger PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME health_ledger_unit COMMAND test_dock_health_ledger)

# The framework knows no component: no component header, no component library, no include circle,
# no file over 600 lines (issue 22; scripts/check_framework.py)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME framework_knows_no_component COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_framework.py ${PROJECT_SOURCE_DIR})
