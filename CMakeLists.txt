cmake_minimum_required(VERSION 3.25)
project(orcvpp VERSION 0.1.0 LANGUAGES CXX)

# The ORC VPP pipeline: stage executables over domain libraries (see README.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# A compiler cache speeds up rebuilds in other checkouts when it is installed.
find_program(ORC_CCACHE ccache)
if(ORC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ORC_CCACHE})
endif()

option(ORC_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(ORC_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
# Unity builds compile the sources of a library or test executable in batches
# of 8, so that the protobuf, GoogleTest and Eigen headers are parsed once a
# batch rather than once a file (a fresh build in less than half the time).
# Turn off to compile file by file (finer rebuilds, or to find a file that is
# not self-contained).
option(ORC_UNITY_BUILD "Compile libraries, tools and tests in unity batches" ON)
set(ORC_UNITY_BATCH 8)

find_package(Protobuf 3.12 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.0 REQUIRED CONFIG)

# Warnings for our own code only; generated protobuf code is compiled without them.
set(ORC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

include(proto/protos.cmake)
add_subdirectory(lib)
add_subdirectory(tools)

if(ORC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ORC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
