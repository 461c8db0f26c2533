cmake_minimum_required(VERSION 3.25)
project(trackcover VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The libraries are linked into the Python extension module (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TRACKCOVER_WERROR "Treat warnings as errors (CI)" OFF)
option(TRACKCOVER_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TRACKCOVER_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(TRACKCOVER_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TRACKCOVER_BUILD_PYTHON "Build the trackcover Python package (pybind11)" ON)
option(TRACKCOVER_FUZZ "Build only the libFuzzer targets and what they link (clang)" OFF)

# Whole-program instrumentation: a library left uninstrumented hides its bugs from ASan, and
# -fno-sanitize-recover makes every UBSan report fatal so ctest sees it (docs/hardening.md).
if(TRACKCOVER_SANITIZE OR TRACKCOVER_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own targets only, never for the Debian packages' headers.
add_library(trackcover_warnings INTERFACE)
target_compile_options(trackcover_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor)
if(TRACKCOVER_WERROR)
  target_compile_options(trackcover_warnings INTERFACE -Werror)
endif()
# GCC's -Wmaybe-uninitialized reports false positives in the sanitized -O1 build (inside
# libstdc++'s std::regex, from tests/sim/test_resources.cpp); the Release build keeps it.
if(TRACKCOVER_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(trackcover_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

if(TRACKCOVER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRACKCOVER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for our own code; the fuzz executables add -fsanitize=fuzzer (main).
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_subdirectory(sim)
  add_subdirectory(tools)  # only the command-line parser library in this mode
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(planners)
add_subdirectory(eval)
add_subdirectory(tools)
if(TRACKCOVER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)

if(TRACKCOVER_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(TRACKCOVER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
