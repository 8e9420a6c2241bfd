cmake_minimum_required(VERSION 3.20)
project(gc2cl VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user says otherwise: the tool and the benchmarks are meant to be measured.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
option(GC2CL_BUILD_TESTS "Build the test suites" ON)
option(GC2CL_BUILD_FRENET "Build the Frenet case study (needs OpenCL)" ON)
option(GC2CL_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(GC2CL_BUILD_BENCHES "Build the benchmarks (helper_runtime/bench, frenet_bench); the sanitizer build leaves them out" ON)
include(Warnings)
include(Sanitizers)
include(Dependencies)
include(CatchMain)


if(GC2CL_BUILD_TESTS)
  enable_testing()
  include(Catch)
endif()

# Exit code a test uses to say "skipped" (no OpenCL platform, no nvcc, no browser): CTest reports
# it as skipped, never as passed.
set(GC2CL_SKIP_RETURN_CODE 77)
# Tests that need an OpenCL device skip with 77 only where there is no OpenCL platform. With
# GC2CL_REQUIRE_DEVICE=1 in the environment at configure time (.ci/run sets it: CI installs PoCL)
# such a skip is a failure: a device test that did not run never passes as skipped.
if("$ENV{GC2CL_REQUIRE_DEVICE}" STREQUAL "1")
  set(GC2CL_DEVICE_SKIP_RETURN_CODE 1077)  # no test exits with it: 77 then fails
else()
  set(GC2CL_DEVICE_SKIP_RETURN_CODE 77)
endif()

# Components can be built alone while they are developed, e.g. -DGC2CL_COMPONENTS=helper_runtime.
set(GC2CL_COMPONENTS "engine;helper_runtime;rulesets;tests;frenet_case" CACHE STRING
    "Top-level folders to build")
foreach(component IN LISTS GC2CL_COMPONENTS)
  if(component STREQUAL "tests" AND NOT GC2CL_BUILD_TESTS)
    continue()
  endif()
  if(component STREQUAL "frenet_case" AND NOT GC2CL_BUILD_FRENET)
    continue()
  endif()
  add_subdirectory(${component})
endforeach()

# install() rules and the exported find_package(gc2cl) package.
include(Install)
