cmake_minimum_required(VERSION 3.20)
project(sprout VERSION 0.1.0 DESCRIPTION "UAV 3-D path planning over terrain through threat zones"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SPROUT_WERROR "Treat compiler warnings as errors" ON)
option(SPROUT_BUILD_TESTS "Build the doctest suite" ON)
option(SPROUT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPROUT_SANITIZE "Build every target with AddressSanitizer and UBSan" OFF)
option(SPROUT_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

# Set before any target exists, so that every sprout target (libraries, CLI, tests, examples) is
# instrumented: a sanitizer misses what happens in uninstrumented code. UB is fatal (no recovery),
# so that it fails a test instead of printing a line nobody reads. See docs/reliability.md.
set(SPROUT_SANITIZE_COMPILE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                                  -fno-omit-frame-pointer)
if(SPROUT_SANITIZE)
  add_compile_options(${SPROUT_SANITIZE_COMPILE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPROUT_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SPROUT_BUILD_FUZZERS needs clang (libFuzzer), e.g. "
                      "-DCMAKE_CXX_COMPILER=clang++-14; this is ${CMAKE_CXX_COMPILER_ID}")
endif()
option(SPROUT_BUILD_PYTHON "Build the Python module when pybind11 and Python 3 are found" ON)
# Shared by default: a plugin loaded by `--plugin`, the Python module and the command line then
# share one copy of sprout in the process (docs/embedding.md). OFF builds static libraries, which
# the installed package supports too.
option(BUILD_SHARED_LIBS "Build sprout's libraries as shared libraries" ON)
include(GNUInstallDirs)

# Every sprout target links this for one consistent set of warnings (as $<BUILD_INTERFACE:...>
# where a static library would otherwise export it).
add_library(sprout_warnings INTERFACE)
target_compile_options(sprout_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SPROUT_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(CLI11 REQUIRED)
# Header-only: Boost.Geometry's R-tree indexes the threats (lib/sprout/scenario/threat_index.cpp).
find_package(Boost 1.74 REQUIRED)

add_subdirectory(lib)
add_subdirectory(plugins)
add_subdirectory(refine)
# sprout::sprout: every library of the exported package at once, for a program that wants it all.
add_library(sprout_all INTERFACE)
add_library(sprout::sprout ALIAS sprout_all)
set_target_properties(sprout_all PROPERTIES EXPORT_NAME sprout)
target_link_libraries(sprout_all INTERFACE sprout::core sprout::io sprout::pipeline sprout::mission
                      sprout::figures sprout::bench sprout::batch sprout::plugins
                      sprout::refine)
install(TARGETS sprout_all EXPORT sproutTargets)
add_subdirectory(cli)
if(SPROUT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SPROUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPROUT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(examples)
add_subdirectory(cmake)
