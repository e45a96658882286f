# An outside project, as a user would write it: it knows only the installed ImpactDocking
# package (tests/install/install_test.sh builds it against a relocated install).
cmake_minimum_required(VERSION 3.16)
project(dock_consumer LANGUAGES C)
find_package(ImpactDocking 0.1 CONFIG REQUIRED)
add_executable(dock-consumer consumer.c)
target_link_libraries(dock-consumer PRIVATE ImpactDocking::sim ImpactDocking::plant ImpactDocking::impedance
                      ImpactDocking::latch_monitor ImpactDocking::gnc)
# where the installed scenarios are, from the package (relative to the install, not this tree)
target_compile_definitions(dock-consumer PRIVATE DOCK_SCENARIO_DIR="${ImpactDocking_DATADIR}/scenarios")
