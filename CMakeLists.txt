cmake_minimum_required(VERSION 3.16)
project(impact_docking VERSION 0.1.0 LANGUAGES C)

# Release unless the caller says otherwise: the benchmarks and the README figures assume it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOCK_WITH_DDS "Build the Cyclone DDS processes" ON)

add_compile_options(-Wall -Wextra -Werror -Wshadow -Wstrict-prototypes)
# Bit-identical results between the in-process simulator and the DDS processes rely on
# every program evaluating the same floating-point expressions the same way.
add_compile_options(-ffp-contract=off)
add_compile_definitions(_XOPEN_SOURCE=700)
if(DOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(CUNIT REQUIRED IMPORTED_TARGET cunit)

enable_testing()
include(cmake/dock_install.cmake)

if(DOCK_WITH_DDS)
  find_package(CycloneDDS 0.10 REQUIRED CONFIG)
endif()

# Each component's folder holds its pure C library (no DDS, no I/O, no globals), its DDS node
# (built when DOCK_WITH_DDS) and its unit tests or a pointer to them.
add_subdirectory(common)
add_subdirectory(plant)
add_subdirectory(components/impedance)
add_subdirectory(components/latch-monitor)
add_subdirectory(plant/command-guard)
add_subdirectory(gnc)
add_subdirectory(runfiles)
add_subdirectory(sim)
add_subdirectory(explore)

# The distributed stack: the IDL topics, the framework every node shares (dds/), the recorder,
# and the tools (launcher, doctor, QoS table).
if(DOCK_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(dds)
  add_subdirectory(components/recorder)
  add_subdirectory(tools)
  add_subdirectory(components/console)
endif()

option(DOCK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(DOCK_FUZZ)
  add_subdirectory(fuzz)
endif()

# What `cmake --install` and the Debian packages carry (programs, data, units, CMake and
# pkg-config files, CPack): docs/decisions.md, "Install layout". Before the tests, which use its lists.
include(cmake/dock_package.cmake)

# OFF for a package build (tests/install/package_test.sh): the programs and libraries alone.
option(DOCK_BUILD_TESTS "Build the tests" ON)
if(DOCK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
