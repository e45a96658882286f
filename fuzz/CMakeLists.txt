# libFuzzer targets (issue 5, item 5): the scenario parser and every sample handler.
# Built with -DDOCK_FUZZ=ON and clang (Debian's clang with libclang-rt-14-dev). For coverage of
# the libraries too, configure the whole build with the fuzzer's instrumentation:
#   CC=clang cmake -S . -B build-fuzz -DDOCK_FUZZ=ON \
#     -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
# (tests/fuzz/run_fuzz.sh does exactly this when the main build is not a fuzz build.)
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DOCK_FUZZ needs clang (libFuzzer): configure with CC=clang")
endif()
if(NOT DOCK_WITH_DDS)
  message(FATAL_ERROR "DOCK_FUZZ needs DOCK_WITH_DDS (the sample handlers and the scenario text are DDS glue)")
endif()

set(DOCK_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(dock-fuzz-scenario fuzz_scenario.c)
target_link_libraries(dock-fuzz-scenario PRIVATE dock_node)
target_compile_options(dock-fuzz-scenario PRIVATE ${DOCK_FUZZ_FLAGS})
target_link_options(dock-fuzz-scenario PRIVATE ${DOCK_FUZZ_FLAGS})
set(DOCK_FUZZ_TARGETS dock-fuzz-scenario)

# One target per topic of the QoS table (dds/dock_qos.h's dock_topic_id: a topic added there gets a
# target, and fuzz_sample.c's switches fail -Wswitch until it has its cases): the same source, the
# topic chosen at compile time.
file(STRINGS ${PROJECT_SOURCE_DIR}/dds/dock_qos.h DOCK_TOPIC_LINES REGEX "^  DOCK_T_[A-Z_]+,")
set(DOCK_TOPICS "")
foreach(line ${DOCK_TOPIC_LINES})
  string(REGEX REPLACE "^  DOCK_T_([A-Z_]+),.*" "\\1" t "${line}")
  list(APPEND DOCK_TOPICS ${t})
endforeach()
list(LENGTH DOCK_TOPICS n_topics)
if(n_topics LESS 11)
  message(FATAL_ERROR "fuzz: found ${n_topics} topics in dds/dock_qos.h, expected every dock_topic_id")
endif()
foreach(topic ${DOCK_TOPICS})
  string(TOLOWER ${topic} lower)
  string(REPLACE "_" "-" lower ${lower})
  add_executable(dock-fuzz-${lower} fuzz_sample.c)
  target_compile_definitions(dock-fuzz-${lower} PRIVATE FUZZ_TOPIC=DOCK_T_${topic})
  # ddsi_cdrstream.h (Cyclone's CDR validation) pulls in ddsrt atomics, which use GNU asm
  set_target_properties(dock-fuzz-${lower} PROPERTIES C_EXTENSIONS ON)
  target_link_libraries(dock-fuzz-${lower} PRIVATE dock_node dock_run dock_plant_msg dock_latch_msg dock_gnc_msg)
  target_compile_options(dock-fuzz-${lower} PRIVATE ${DOCK_FUZZ_FLAGS})
  target_link_options(dock-fuzz-${lower} PRIVATE ${DOCK_FUZZ_FLAGS})
  list(APPEND DOCK_FUZZ_TARGETS dock-fuzz-${lower})
endforeach()
set_target_properties(${DOCK_FUZZ_TARGETS} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
add_custom_target(dock-fuzz-all DEPENDS ${DOCK_FUZZ_TARGETS})
set(DOCK_FUZZ_TARGETS ${DOCK_FUZZ_TARGETS} PARENT_SCOPE)
