# dock-console (issue 13): the live mission console. A tool, not a component: it reads every topic
# and writes none (docs/console.md). libmicrohttpd serves Open MCT (fetched by npm ci into
# node_modules/, scripts/install-deps.sh) and the plugin in web/; the web files go to
# share/console/ in the build tree and share/impact_docking/console/ installed (common/dock_paths.h).
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
find_package(Threads REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# The admission rules against web attackers (issue 28, item 6): a pure library, unit-tested beside it.
add_library(dock_console_guard STATIC console_guard.c)
target_include_directories(dock_console_guard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(test_console_guard test_console_guard.c)
target_link_libraries(test_console_guard PRIVATE dock_console_guard dock_common PkgConfig::CUNIT)
target_include_directories(test_console_guard PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME console_guard_unit COMMAND test_console_guard)

add_library(dock_console STATIC console_dict.c console_derived.c console_store.c console_http.c console_dds.c
            console_h5.c)
target_include_directories(dock_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(dock_console PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(dock_console PUBLIC dock_console_guard dock_node dock_idl_fields dock_h5_types PkgConfig::MHD PkgConfig::CJSON ${HDF5_C_LIBRARIES}
                      Threads::Threads m)
add_executable(dock-console dock_console_main.c)
target_link_libraries(dock-console PRIVATE dock_console)

# The web root in the build tree: the plugin's files copied at each build, Open MCT's bundle linked.
set(DOCK_CONSOLE_OPENMCT ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/openmct/dist)
if(NOT EXISTS ${DOCK_CONSOLE_OPENMCT}/openmct.js)
  message(WARNING "Open MCT is not in ${DOCK_CONSOLE_OPENMCT}: run scripts/install-deps.sh (npm ci); dock-console "
                  "refuses to start without it and its tests fail")
endif()
file(GLOB DOCK_CONSOLE_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
add_custom_target(dock_console_web ALL
                  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/console
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${DOCK_CONSOLE_WEB} ${CMAKE_BINARY_DIR}/share/console/
                  COMMAND ${CMAKE_COMMAND} -E create_symlink ${DOCK_CONSOLE_OPENMCT} ${CMAKE_BINARY_DIR}/share/console/openmct
                  DEPENDS ${DOCK_CONSOLE_WEB} COMMENT "dock-console's web files")
add_dependencies(dock-console dock_console_web)
install(FILES ${DOCK_CONSOLE_WEB} DESTINATION ${DOCK_INSTALL_DATADIR}/console COMPONENT runtime)
install(DIRECTORY ${DOCK_CONSOLE_OPENMCT}/ DESTINATION ${DOCK_INSTALL_DATADIR}/console/openmct COMPONENT runtime
        PATTERN "*.map" EXCLUDE)

add_subdirectory(tests)

# The ring store's ranges, to the nanosecond (test_console_store.c)
add_executable(test_console_store test_console_store.c)
target_link_libraries(test_console_store PRIVATE dock_console PkgConfig::CUNIT)
target_include_directories(test_console_store PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME console_store_unit COMMAND test_console_store)
