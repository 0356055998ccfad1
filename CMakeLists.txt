cmake_minimum_required(VERSION 3.25)
project(abrade VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the physics runs are long, and the tests use the same build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ABRADE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ABRADE_BUILD_TESTS "Build the test suite" ON)
option(ABRADE_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(ABRADE_NATIVE "Compile for this machine's processor (-march=native); OFF for a portable binary" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Precompiled.cmake)

enable_testing()

add_subdirectory(core)
add_subdirectory(mechanics)
add_subdirectory(thermal)
add_subdirectory(viz)
add_subdirectory(coupling)
if(ABRADE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
