cmake_minimum_required(VERSION 3.22)
project(wearplace VERSION 0.1.0 DESCRIPTION "Robot base placement by joint wear" LANGUAGES CXX)

# default build type: Release (single-config generators only)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# C++17: Debian's Simbody headers do not compile as C++20 (docs/dependencies.md)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WEARPLACE_BUILD_TESTS "Build the unit and integration tests (needs scripts/install-deps.sh --test)" OFF)
option(WEARPLACE_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(WEARPLACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WEARPLACE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan and UBSan on)" OFF)
# the fuzz build's sanitizers: `undefined` alone runs the mesh target some times faster (tests/fuzz/README.md)
set(WEARPLACE_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the WEARPLACE_FUZZ build: address,undefined or undefined")
# warnings are errors in CI (the CI runner sets CI=true) and when asked for
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(WEARPLACE_WERROR "Treat warnings of the project's own targets as errors" ${_werror_default})

# ccache when present
find_program(WEARPLACE_CCACHE ccache)
if(WEARPLACE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${WEARPLACE_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ProjectOptions)
include(Dependencies)
include(WearplaceModule)
include(Version)

add_subdirectory(src)

if(WEARPLACE_BUILD_TESTS OR WEARPLACE_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WEARPLACE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(TARGETS wearplace RUNTIME DESTINATION bin)
