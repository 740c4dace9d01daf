cmake_minimum_required(VERSION 3.25)
project(IAStudio VERSION 0.1.0 LANGUAGES C CXX)

# Interval assignment for swept hex meshing: engine (no Qt/VTK), ui (Qt6 + VTK), app (GUI + CLI).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors in CI (.ci/run); off by default so a newer compiler does not stop a user.
option(IASTUDIO_WERROR "Treat warnings as errors" OFF)
option(IASTUDIO_BUILD_TESTS "Build the test suites" ON)
option(IASTUDIO_BUILD_GUI "Build the Qt GUI" ON)
# The fuzzing build (cmake/fuzz.sh, clang): the engine and its libFuzzer harnesses only.
option(IASTUDIO_FUZZ "Build only the engine and its libFuzzer harnesses (clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(IastudioWarnings)

add_subdirectory(engine)
if(IASTUDIO_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(bench)

if(IASTUDIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
