# The docking topics: the only definition of every message. idlc_generate makes an INTERFACE
# library whose consumers would each compile the generated .c again: wrap it in one static
# library so the type support is compiled once (cyclone-notes.md).
idlc_generate(TARGET docking_idl_gen FILES docking.idl dock_fault_topic.idl DEFAULT_EXTENSIBILITY final)

add_library(dock_idl STATIC ${CMAKE_CURRENT_BINARY_DIR}/docking.c ${CMAKE_CURRENT_BINARY_DIR}/dock_fault_topic.c)
add_dependencies(dock_idl docking_idl_gen)
target_include_directories(dock_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dock_idl PUBLIC CycloneDDS::ddsc)
# Generated code is not ours to keep warning-free.
target_compile_options(dock_idl PRIVATE -Wno-error -Wno-shadow -Wno-strict-prototypes)

# The members of every IDL struct with their offsets and units (the [unit] their comments start
# with): what dock-recorder writes into recording.h5, generated so that no unit is typed twice.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(DOCK_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/docking.idl ${CMAKE_CURRENT_SOURCE_DIR}/dock_fault_topic.idl)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/dock_idl_fields.c
                   COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/idl_fields.py
                           ${CMAKE_CURRENT_BINARY_DIR}/dock_idl_fields.c ${DOCK_IDL_FILES}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl_fields.py ${DOCK_IDL_FILES}
                   COMMENT "Field table of the IDL structs (units from their comments)")
add_library(dock_idl_fields STATIC ${CMAKE_CURRENT_BINARY_DIR}/dock_idl_fields.c dock_idl_lookup.c)
target_include_directories(dock_idl_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dock_idl_fields PUBLIC dock_idl)

# Any sample as JSON by that table (dock-echo; idl/dock_idl_json.h)
add_library(dock_idl_json STATIC dock_idl_json.c)
target_link_libraries(dock_idl_json PUBLIC dock_idl_fields PkgConfig::CJSON m)

# The IDL itself, for another vendor's candidate (fastddsgen, dock-conformance): build/share/idl/
# here, share/impact_docking/idl/ installed.
foreach(f docking.idl dock_fault_topic.idl)
  configure_file(${f} ${CMAKE_BINARY_DIR}/share/idl/${f} COPYONLY)
endforeach()
install(FILES ${DOCK_IDL_FILES} DESTINATION ${DOCK_INSTALL_DATADIR}/idl COMPONENT runtime)
