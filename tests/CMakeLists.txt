# One folder per area; each test is a CUnit program registered with CTest.
function(dock_add_cunit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE PkgConfig::CUNIT)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(design)
if(DOCK_WITH_DDS)
  add_subdirectory(dds)
endif()
