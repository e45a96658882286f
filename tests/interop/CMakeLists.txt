# A second vendor (issue 6): eProsima Fast DDS 2.9 peers built from idl/docking.idl with
# fastddsgen at build time, and the RTPS wire check with tshark. Every Fast DDS process runs in a
# network namespace that its test creates (ns_run.sh), with the loopback-only profile; each test
# has its own domain (100-102) and a TIMEOUT. Without Fast DDS / fastddsgen / tshark the tests are
# registered anyway and FAIL saying what is missing (scripts/packages/interop.txt): CI installs every
# tool, and a wire check that quietly became Cyclone-only would claim what it did not check.
# They skip (77) only when not run as root (network namespaces need it; CI runs as root).
set(IOP_BIN ${CMAKE_BINARY_DIR}/bin)
set(IOP_TBIN ${CMAKE_BINARY_DIR}/tests)
set(IOP_WORK ${CMAKE_CURRENT_BINARY_DIR})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(IOP_PROFILE ${HERE}/fastdds-loopback.xml)

find_package(fastrtps 2.9 QUIET CONFIG)
find_package(fastcdr QUIET CONFIG)
find_program(FASTDDSGEN fastddsgen)
find_program(TSHARK tshark)
find_program(IP_CMD ip)

set(IOP_MISSING "")
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND OR NOT FASTDDSGEN)
  set(IOP_MISSING "Fast DDS 2.9 (libfastrtps-dev, fastddsgen) is not installed: scripts/install-deps.sh installs it")
  message(WARNING "interop: ${IOP_MISSING}; the Fast DDS tests will fail")
else()
  enable_language(CXX)
  # the project's warning flags include a C-only one; C++ here gets the others (-Werror included)
  get_directory_property(iop_opts COMPILE_OPTIONS)
  list(REMOVE_ITEM iop_opts -Wstrict-prototypes)
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${iop_opts}")
  set(GEN ${CMAKE_CURRENT_BINARY_DIR}/fastdds_gen)
  set(GEN_SRC ${GEN}/docking.cxx ${GEN}/dockingPubSubTypes.cxx ${GEN}/dock_fault_topic.cxx
              ${GEN}/dock_fault_topicPubSubTypes.cxx)
  file(MAKE_DIRECTORY ${GEN}/tmp)
  # fastddsgen leaves its preprocessed IDL in its temporary directory (default /tmp): give it one.
  add_custom_command(OUTPUT ${GEN_SRC} ${GEN}/docking.h ${GEN}/dockingPubSubTypes.h ${GEN}/dock_fault_topic.h
                            ${GEN}/dock_fault_topicPubSubTypes.h
                     COMMAND ${FASTDDSGEN} -replace -t ${GEN}/tmp -d ${GEN}
                             ${PROJECT_SOURCE_DIR}/idl/docking.idl ${PROJECT_SOURCE_DIR}/idl/dock_fault_topic.idl
                     # fastddsgen 2.x names the module's constants unqualified outside the module
                     # in the .cxx (bounded strings): qualify them.
                     COMMAND sed -i "s/fixed_string<MAX_/fixed_string<Docking::MAX_/g" ${GEN}/docking.cxx
                     DEPENDS ${PROJECT_SOURCE_DIR}/idl/docking.idl ${PROJECT_SOURCE_DIR}/idl/dock_fault_topic.idl
                     WORKING_DIRECTORY ${GEN}
                     COMMENT "fastddsgen idl/docking.idl" VERBATIM)
  add_library(dock_fastdds_types STATIC ${GEN_SRC})
  target_include_directories(dock_fastdds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(dock_fastdds_types PUBLIC fastrtps fastcdr)
  target_compile_options(dock_fastdds_types PRIVATE -Wno-error -Wno-shadow -w)
  set_target_properties(dock_fastdds_types PROPERTIES CXX_STANDARD 11)
  foreach(role sensors impedance latch-monitor gnc)
    add_executable(dock-fastdds-${role} fastdds_peer.cpp)
    target_link_libraries(dock-fastdds-${role} PRIVATE dock_fastdds_types dock_node dock_impedance dock_latch_monitor
                          dock_gnc_node)
    set_target_properties(dock-fastdds-${role} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                          CXX_STANDARD 11)
  endforeach()
  target_compile_definitions(dock-fastdds-sensors PRIVATE PEER_SENSORS)
  target_compile_definitions(dock-fastdds-latch-monitor PRIVATE PEER_MONITOR)
  target_compile_definitions(dock-fastdds-gnc PRIVATE PEER_GNC)
endif()
set(TSHARK_MISSING "")
if(NOT TSHARK)
  set(TSHARK_MISSING "tshark is not installed: scripts/install-deps.sh installs it")
  message(WARNING "interop: ${TSHARK_MISSING}; the wire check will fail")
endif()

# In the sanitizer build: Debian's libfastrtps 2.9 deletes a StatisticsReaderImpl through a base
# pointer of another size in its own destructors (new-delete-type-mismatch, inside the library)
# and keeps allocations to exit; those two checks are off for these tests only. Every other
# AddressSanitizer and UBSan check stays on, and our processes are leak-checked everywhere else.
set(IOP_ASAN "")
if(DOCK_SANITIZE)
  set(IOP_ASAN ";ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=0:detect_stack_use_after_return=1")
endif()

function(iop_add_test name domain timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS "dds;interop" SKIP_RETURN_CODE 77
                       ENVIRONMENT "CYCLONEDDS_URI=;DOCK_TEST_DOMAIN=${domain};IOP_MISSING=${IOP_MISSING};TSHARK_MISSING=${TSHARK_MISSING}${IOP_ASAN}")
endfunction()

iop_add_test(interop_fastdds_reads_plant_sensors_as_recorded 100 90
             sh ${HERE}/fastdds_sensors.sh ${IOP_BIN} ${IOP_TBIN} ${IOP_WORK}/sensors 100 ${IOP_PROFILE})
iop_add_test(interop_fastdds_impedance_latches_case_F 101 120
             sh ${HERE}/fastdds_impedance.sh ${IOP_BIN} ${IOP_TBIN} ${IOP_WORK}/impedance 101 ${IOP_PROFILE})
# DDS Security across the vendors: what Debian 12's Fast DDS 2.9.1 and Cyclone 0.10.2 do (docs/conformance.md)
iop_add_test(interop_fastdds_secured_is_not_authenticated_as_reported 119 120
             sh ${HERE}/fastdds_secure.sh ${IOP_BIN} ${IOP_TBIN} ${IOP_WORK}/secure 119 ${IOP_PROFILE})
iop_add_test(interop_rtps_wire_matches_docs 102 90
             sh ${HERE}/wire_check.sh ${IOP_BIN} ${IOP_WORK}/wire 102 ${HERE})

# The kit (docs/conformance.md, "The kit") with the Fast DDS candidates: in their own network
# namespace (dock-conformance --netns), the loopback-only profile. They and the reference runs
# make the vendor-by-role matrix of docs/conformance.md (drift test below).
set(KIT sh ${PROJECT_SOURCE_DIR}/tests/conformance/kit.sh ${IOP_BIN} ${IOP_TBIN})
set(IOP_FASTDDS FASTRTPS_DEFAULT_PROFILES_FILE=${IOP_PROFILE})
iop_add_test(conformance_kit_fastdds_impedance_passes 112 240 ${KIT} ${IOP_WORK}/kit_fastdds_impedance 112
             dock-impedance dock-fastdds-impedance lockstep pass - ${IOP_FASTDDS})
iop_add_test(conformance_kit_fastdds_latch_monitor_passes 114 240 ${KIT} ${IOP_WORK}/kit_fastdds_monitor 114
             dock-latch-monitor dock-fastdds-latch-monitor lockstep pass - ${IOP_FASTDDS})
iop_add_test(conformance_kit_fastdds_gnc_passes 116 240 ${KIT} ${IOP_WORK}/kit_fastdds_gnc 116
             dock-gnc dock-fastdds-gnc lockstep pass - ${IOP_FASTDDS})
iop_add_test(conformance_kit_fastdds_gnc_guided_passes 117 240 ${KIT} ${IOP_WORK}/kit_fastdds_gnc_guided 117
             dock-gnc dock-fastdds-gnc lockstep pass - ${IOP_FASTDDS})
set_property(TEST conformance_kit_fastdds_gnc_guided_passes APPEND PROPERTY ENVIRONMENT
             "KIT_FLAGS=--netns --set approach=guided --set settle_time=6")
# real time: not in the sanitized build, as the reference real-time run (tests/conformance)
set(IOP_KIT_TESTS conformance_kit_fastdds_impedance_passes conformance_kit_fastdds_latch_monitor_passes
    conformance_kit_fastdds_gnc_passes)
if(NOT DOCK_SANITIZE)
  iop_add_test(conformance_kit_fastdds_impedance_realtime_passes 113 240 ${KIT} ${IOP_WORK}/kit_fastdds_impedance_rt 113
               dock-impedance dock-fastdds-impedance realtime pass - ${IOP_FASTDDS})
  set_tests_properties(conformance_kit_fastdds_impedance_realtime_passes PROPERTIES RUN_SERIAL TRUE)
  list(APPEND IOP_KIT_TESTS conformance_kit_fastdds_impedance_realtime_passes)
endif()
foreach(t ${IOP_KIT_TESTS})
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "KIT_FLAGS=--netns")
endforeach()
foreach(t ${IOP_KIT_TESTS} conformance_kit_fastdds_gnc_guided_passes)
  set_property(TEST ${t} APPEND PROPERTY LABELS conformance)
  set_tests_properties(${t} PROPERTIES FIXTURES_SETUP conformance_matrix)
endforeach()
# not in the sanitized build, whose suite has no real-time reference run (tests/conformance)
if(NOT DOCK_SANITIZE)
  set(CONF_W ${CMAKE_BINARY_DIR}/tests/conformance)
  add_test(NAME conformance_matrix_doc_matches_the_reports
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/conformance/check_matrix_doc.sh ${IOP_BIN}/dock-conformance
                   ${PROJECT_SOURCE_DIR}/docs/conformance.md
                   ${CONF_W}/kit_dock-impedance.xml ${CONF_W}/kit_dock-latch-monitor.xml ${CONF_W}/kit_dock-gnc.xml
                   ${CONF_W}/kit_gnc_guided.xml ${CONF_W}/kit_dock-recorder.xml ${CONF_W}/kit_dock-plant.xml
                   ${CONF_W}/kit_impedance_rt.xml ${IOP_WORK}/kit_fastdds_impedance.xml
                   ${IOP_WORK}/kit_fastdds_impedance_rt.xml ${IOP_WORK}/kit_fastdds_monitor.xml
                   ${IOP_WORK}/kit_fastdds_gnc.xml ${IOP_WORK}/kit_fastdds_gnc_guided.xml)
  set_tests_properties(conformance_matrix_doc_matches_the_reports PROPERTIES TIMEOUT 30 LABELS conformance
                       FIXTURES_REQUIRED conformance_matrix)
endif()
