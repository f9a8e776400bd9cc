cmake_minimum_required(VERSION 3.22)
project(cmotion VERSION 0.1.0 LANGUAGES CXX)

option(CMOTION_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(CMOTION_BUILD_BENCHMARKS "Build the Google Benchmark suite into 'cmotion bench'" ON)
option(CMOTION_ENABLE_ASAN "Build with AddressSanitizer" OFF)
option(CMOTION_ENABLE_UBSAN "Build with UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/Dependencies.cmake)
include(cmake/Python.cmake)
include(cmake/Targets.cmake)

add_subdirectory(src/cmotion)
if(CMOTION_PYTHON)
  add_subdirectory(src/pycmotion)
endif()

if(CMOTION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
