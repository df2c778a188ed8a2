cmake_minimum_required(VERSION 3.25)
project(cartwheel VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Euler solver for bodies in prescribed motion on multilevel Cartesian cut-cell meshes")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CARTWHEEL_TESTS "Build the test suite" ON)
option(CARTWHEEL_BENCHMARKS "Build the benchmarks" OFF)
option(CARTWHEEL_WERROR "Treat warnings as errors" ON)
option(CARTWHEEL_MPI "Build with MPI (not used yet)" OFF)
option(CARTWHEEL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

message(STATUS "cartwheel ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}")
message(STATUS "  CARTWHEEL_TESTS=${CARTWHEEL_TESTS} CARTWHEEL_BENCHMARKS=${CARTWHEEL_BENCHMARKS}")
message(STATUS "  CARTWHEEL_WERROR=${CARTWHEEL_WERROR} CARTWHEEL_SANITIZE=${CARTWHEEL_SANITIZE} CARTWHEEL_MPI=${CARTWHEEL_MPI}")

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Stage.cmake)

add_subdirectory(common)
add_subdirectory(mesher)
add_subdirectory(remap)
add_subdirectory(solver)

if(CARTWHEEL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
