add_library(dock_plant STATIC plant.c plant_linalg.c)
target_include_directories(dock_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_plant PUBLIC dock_common m)
