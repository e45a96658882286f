add_library(dock_impedance STATIC dock_impedance.c)
target_include_directories(dock_impedance PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(dock_impedance PUBLIC dock_common m)
dock_export_library(dock_impedance impedance dock_impedance.h)

# The node (unit tests of the law: tests/core/test_components.c; of the node: tests/dds).
if(DOCK_WITH_DDS)
  add_library(dock_impedance_node STATIC dock_impedance_node.c)
  target_include_directories(dock_impedance_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_impedance_node PUBLIC dock_node dock_impedance)
  add_executable(dock-impedance dock_impedance_main.c)
  target_link_libraries(dock-impedance PRIVATE dock_impedance_node)
endif()
