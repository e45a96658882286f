# The reproducer for the Cyclone DDS maintainers (README.md): not a CTest test, but it must build.
idlc_generate(TARGET pmd_repro_type_gen FILES repro_type.idl DEFAULT_EXTENSIBILITY final)
add_library(pmd_repro_type STATIC ${CMAKE_CURRENT_BINARY_DIR}/repro_type.c)
add_dependencies(pmd_repro_type pmd_repro_type_gen)
target_include_directories(pmd_repro_type PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(pmd_repro_type PUBLIC CycloneDDS::ddsc)
target_compile_options(pmd_repro_type PRIVATE -Wno-error -Wno-shadow -Wno-strict-prototypes)

add_executable(pmd-repro pmd_repro.c)
target_link_libraries(pmd-repro PRIVATE pmd_repro_type)
set_target_properties(pmd-repro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
