add_library(dock_latch_monitor STATIC dock_latch_monitor.c)
target_include_directories(dock_latch_monitor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_latch_monitor PUBLIC dock_common m)
dock_export_library(dock_latch_monitor latch_monitor dock_latch_monitor.h)

# The node (unit tests of the monitor: tests/core/test_components.c; of the node: tests/dds, tests/deploy).
if(DOCK_WITH_DDS)
  # the monitor's messages: LatchStatus and LatchEdge <-> its summary and observations, and
  # LatchStatus's domain check
  add_library(dock_latch_msg STATIC dock_latch_msg.c)
  target_include_directories(dock_latch_msg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dock_latch_msg PUBLIC dock_node dock_latch_monitor)
  add_library(dock_latch_monitor_node STATIC dock_latch_monitor_node.c)
  target_include_directories(dock_latch_monitor_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dock_latch_monitor_node PUBLIC dock_node dock_latch_monitor dock_latch_msg)
  add_executable(dock-latch-monitor dock_latch_monitor_main.c)
  target_link_libraries(dock-latch-monitor PRIVATE dock_latch_monitor_node)
endif()
