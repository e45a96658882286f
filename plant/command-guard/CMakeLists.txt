add_library(dock_command_guard STATIC command_guard.c)
target_include_directories(dock_command_guard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_command_guard PUBLIC dock_common m)

# The unit tests live next to the library: every rule and each edge of each bound.
add_executable(test_command_guard test_command_guard.c)
target_link_libraries(test_command_guard PRIVATE dock_command_guard PkgConfig::CUNIT)
target_include_directories(test_command_guard PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME command_guard_unit COMMAND test_command_guard)
