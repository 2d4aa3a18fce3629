cmake_minimum_required(VERSION 3.25)
project(dta VERSION 0.1.0 LANGUAGES CXX)

# dta: dynamic multi-robot task allocation toolkit.
# Layers (each a library linking only the layers below it):
#   model -> solvers -> oracle -> sim -> tuning -> benchmarks -> plots -> app (the `dta` program)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the libraries are static; the Python module (python/) is a shared object that links them
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DTA_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(DTA_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(DTA_SANITIZE_THREAD "Build with the thread sanitizer (for the threaded harness tests)" OFF)
option(DTA_BUILD_TESTS "Build the test suite" ON)
option(DTA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DTA_FUZZ "Build the libFuzzer targets under tests/fuzz (needs clang)" OFF)
option(DTA_BUILD_PYTHON "Build the dta Python module under python/ (pybind11)" ON)

find_program(DTA_CCACHE ccache)
if(DTA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DTA_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DtaWarnings)
include(DtaDependencies)

# the data folder shipped with the sources (survey, suitability matrix, scenarios, configs)
set(DTA_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

if(DTA_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(model)
add_subdirectory(solvers)
add_subdirectory(oracle)
add_subdirectory(sim)
add_subdirectory(tuning)
add_subdirectory(benchmarks)
add_subdirectory(plots)
add_subdirectory(app)
add_subdirectory(examples)
# the module is loaded into an uninstrumented python3, which the sanitizer runtimes refuse
if(DTA_BUILD_PYTHON AND NOT (DTA_SANITIZE OR DTA_SANITIZE_THREAD OR DTA_FUZZ))
  add_subdirectory(python)
endif()
if(DTA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DTA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
