find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# One doctest executable holds every unit suite (test_*.cpp); CTest sees each test case.
file(GLOB SPROUT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# fuzz/fuzz_inputs.cpp: what the fuzz targets do with one input; test_fuzz_corpus.cpp replays the
# corpus through it.
add_executable(sprout_tests doctest_main.cpp ${SPROUT_TEST_SOURCES} fuzz/fuzz_inputs.cpp)
target_include_directories(sprout_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sprout_tests PRIVATE sprout::core sprout::plugins sprout::refine doctest::doctest GDAL::GDAL sprout_warnings)

# Tests may read the team's shared data beside the project; a user's clone has none, and those
# tests then report themselves skipped (they print "SKIPPED:").
get_filename_component(SPROUT_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(sprout_tests PRIVATE
  SPROUT_SHARED_DATA_DIR="${SPROUT_SHARED_DATA_DIR}"
  SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPROUT_CLI_PATH="$<TARGET_FILE:sprout>")
add_dependencies(sprout_tests sprout)

doctest_discover_tests(sprout_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# With pagmo2: the pagmo:* seeders join the seeder conformance suite, and the plugin's own suites
# are one more binary (tests/pagmo/).
if(TARGET sprout::pagmo)
  target_link_libraries(sprout_tests PRIVATE sprout::pagmo)
  add_subdirectory(pagmo)
endif()

# Benchmark programs (not run by CTest: speed is measured, not asserted). See docs/benchmarks.md.
if(SPROUT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sprout_bench_objective bench/objective_bench.cpp)
  target_link_libraries(sprout_bench_objective PRIVATE sprout::core benchmark::benchmark
                        sprout_warnings)
  target_compile_definitions(sprout_bench_objective PRIVATE SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(SPROUT_BUILD_BENCHMARKS)
  add_executable(sprout_bench_plant_growth bench/plant_growth_bench.cpp)
  target_link_libraries(sprout_bench_plant_growth PRIVATE sprout::core sprout::plugins
                        sprout_warnings)
  target_compile_definitions(sprout_bench_plant_growth PRIVATE
                             SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Wall-time limits, measured from outside: a separate binary that CTest runs alone (RUN_SERIAL),
# because a timing needs the cores to itself. Not built under the sanitizers, whose slowdown is
# not the planner's.
if(NOT SPROUT_SANITIZE)
  add_executable(sprout_timing_tests doctest_main.cpp timing/test_time_limits.cpp)
  target_include_directories(sprout_timing_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sprout_timing_tests PRIVATE sprout::core sprout::plugins sprout::refine
                        doctest::doctest sprout_warnings)
  if(TARGET sprout::pagmo)
    target_link_libraries(sprout_timing_tests PRIVATE sprout::pagmo)
  endif()
  doctest_discover_tests(sprout_timing_tests TEST_PREFIX "timing: "
    PROPERTIES RUN_SERIAL TRUE LABELS timing)
endif()
