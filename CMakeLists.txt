cmake_minimum_required(VERSION 3.25)
project(flapsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(FLAPSIM_WERROR "Treat warnings as errors (CI)" OFF)
option(FLAPSIM_BUILD_TESTS "Build the test suite" ON)
option(FLAPSIM_BUILD_BENCH "Build the benchmarks" ON)
option(FLAPSIM_BUILD_CFD_VALIDATION
  "Build the long flow and 3D-wing validation executables (label cfd_validation; CI's sanitizer phase skips them)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_library(flapsim_warnings INTERFACE)
target_compile_options(flapsim_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${FLAPSIM_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(GSL REQUIRED)
find_package(NLopt REQUIRED CONFIG)  # flapsim optimize (libnlopt-dev)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_path(UDUNITS2_INCLUDE_DIR udunits2.h PATH_SUFFIXES udunits2 REQUIRED)
find_library(UDUNITS2_LIBRARY udunits2 REQUIRED)

# Python with matplotlib for `flapsim plot`: Debian's interpreter, not a pyenv shim on PATH.
set(FLAPSIM_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with matplotlib")
set(FLAPSIM_PLOT_SCRIPT "${CMAKE_SOURCE_DIR}/python/flapsim_plot.py")

add_subdirectory(src/flapsim)
add_subdirectory(apps/flapsim)

if(FLAPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLAPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(bench)
endif()
