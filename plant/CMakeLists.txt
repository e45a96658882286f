add_library(dock_plant STATIC dock_plant.c dock_plant_linalg.c)
target_include_directories(dock_plant PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_plant PUBLIC dock_common m)
dock_export_library(dock_plant plant dock_plant.h)

# The sensor models and the trajectory row: the in-process run and the plant node share them.
add_library(dock_plant_sensors STATIC dock_sensors.c dock_loads.c)
target_link_libraries(dock_plant_sensors PUBLIC dock_plant dock_latch_monitor)
dock_export_library(dock_plant_sensors plant_sensors dock_sensors.h dock_loads.h)

# The plant node (unit tests: tests/core/test_plant.c; the node's: tests/dds, tests/deploy).
if(DOCK_WITH_DDS)
  # the plant's messages: PlantTruth <-> rows and events, and PlantTruth's domain check
  add_library(dock_plant_msg STATIC dock_plant_msg.c)
  target_include_directories(dock_plant_msg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dock_plant_msg PUBLIC dock_node dock_plant_sensors)
  add_library(dock_plant_node STATIC dock_plant_node.c)
  target_include_directories(dock_plant_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dock_plant_node PUBLIC dock_node dock_command_guard dock_plant_msg dock_latch_msg)
  add_executable(dock-plant dock_plant_main.c)
  target_link_libraries(dock-plant PRIVATE dock_plant_node)
  # issue 28, item 7: the actuator limit is the plant host's; a hostile GNC's F_c_max = 1e9 cannot
  # raise it (domain 137; dock-bad-commander from tests/dds)
  add_test(NAME plant_actuator_limit_is_the_hosts_gnc_cannot_raise_it
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/actuator_limit.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tests
                   ${CMAKE_CURRENT_BINARY_DIR}/actuator_limit 137)
  set_tests_properties(plant_actuator_limit_is_the_hosts_gnc_cannot_raise_it PROPERTIES TIMEOUT 240 LABELS dds
                       ENVIRONMENT "CYCLONEDDS_URI=;DOCK_TEST_DOMAIN=137")
endif()
