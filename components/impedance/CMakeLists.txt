add_library(dock_impedance STATIC impedance.c)
target_include_directories(dock_impedance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_impedance PUBLIC dock_common m)
