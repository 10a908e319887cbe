cmake_minimum_required(VERSION 3.18)
project(sacher VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SACHER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SACHER_BUILD_BENCH "Build the benchmark program" ON)
option(SACHER_BUILD_PYTHON "Build the Python package (pybind11)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SacherCcache)
include(SacherWarnings)
include(SacherDeps)

# Dependency order: core <- envs <- agents <- experiments, core <- control.
foreach(module core envs control agents experiments)
  add_subdirectory(${module})
endforeach()

if(SACHER_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SACHER_BUILD_TESTS)
  enable_testing()
  include(SacherTest)
  add_subdirectory(tests)
endif()
if(SACHER_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
