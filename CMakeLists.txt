cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's VTK::mpi target needs MPI::MPI_C (docs/architecture.md).
project(Waterline VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Inspection workbench for partially submerged marine structures")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WATERLINE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WATERLINE_TSAN "Build with ThreadSanitizer (the dev-tsan preset)" OFF)
if(WATERLINE_SANITIZE AND WATERLINE_TSAN)
  message(FATAL_ERROR "WATERLINE_SANITIZE and WATERLINE_TSAN cannot be combined")
endif()

option(WATERLINE_BUILD_TESTS "Build the test suite" ON)
option(WATERLINE_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(WATERLINE_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)
set(WATERLINE_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real sensor data used by tests and benchmarks (never copied into the project)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(WaterlineWarnings)
include(WaterlineDependencies)

enable_testing()

add_subdirectory(core)
add_subdirectory(resources)
add_subdirectory(widgets)
add_subdirectory(app)
# The reader entry points always (tests/fuzz replays the saved inputs through them); the
# fuzzers only with WATERLINE_FUZZ.
add_subdirectory(fuzz)
if(WATERLINE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(WATERLINE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(packaging)
add_subdirectory(translations)
