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
