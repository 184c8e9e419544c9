find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# One doctest executable holds every unit suite (test_*.cpp); CTest sees each test case.
file(GLOB SPROUT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# fuzz/fuzz_inputs.cpp: what the fuzz targets do with one input; test_fuzz_corpus.cpp replays the
# corpus through it.
add_executable(sprout_tests doctest_main.cpp ${SPROUT_TEST_SOURCES} fuzz/fuzz_inputs.cpp)
target_include_directories(sprout_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The tests' own code at -O1: it is checks and calls into the libraries, which keep their -O2/-O3.
# This saves a third of the suite's compile time, and the suite runs as fast.
target_compile_options(sprout_tests PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
target_link_libraries(sprout_tests PRIVATE sprout::sprout doctest::doctest GDAL::GDAL sprout_warnings)
# GeographicLib itself: the mission tests convert the files' positions back independently.
target_link_libraries(sprout_tests PRIVATE PkgConfig::GEOGRAPHICLIB)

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
  target_link_libraries(sprout_bench_objective PRIVATE sprout::io benchmark::benchmark
                        sprout_warnings)
  target_compile_definitions(sprout_bench_objective PRIVATE SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(SPROUT_BUILD_BENCHMARKS)
  add_executable(sprout_bench_plant_growth bench/plant_growth_bench.cpp)
  target_link_libraries(sprout_bench_plant_growth PRIVATE sprout::io sprout::plugins
                        sprout_warnings)
  target_compile_definitions(sprout_bench_plant_growth PRIVATE
                             SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(SPROUT_BUILD_BENCHMARKS)
  # Runs `sprout plan` as a user does, in a process of its own, for its wall time and peak size.
  add_executable(sprout_bench_scaling bench/scaling_bench.cpp)
  target_link_libraries(sprout_bench_scaling PRIVATE sprout::io sprout_warnings)
  target_compile_definitions(sprout_bench_scaling PRIVATE SPROUT_CLI_PATH="$<TARGET_FILE:sprout>")
  add_dependencies(sprout_bench_scaling sprout)
endif()
if(SPROUT_BUILD_BENCHMARKS)
  # `sprout batch run` against the same plans in one loop of plan_path (docs/batch.md).
  add_executable(sprout_bench_batch bench/batch_overhead_bench.cpp)
  target_link_libraries(sprout_bench_batch PRIVATE sprout::batch sprout::plugins sprout::refine
                        sprout_warnings)
  target_compile_definitions(sprout_bench_batch PRIVATE SPROUT_CLI_PATH="$<TARGET_FILE:sprout>")
  add_dependencies(sprout_bench_batch sprout)
endif()

# Wall-time limits, measured from outside: a separate binary that CTest runs alone (RUN_SERIAL),
# because a timing needs the cores to itself. Not built under the sanitizers, whose slowdown is
# not the planner's.
if(NOT SPROUT_SANITIZE)
  add_executable(sprout_timing_tests doctest_main.cpp timing/test_time_limits.cpp)
  target_include_directories(sprout_timing_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sprout_timing_tests PRIVATE sprout::sprout
                        doctest::doctest sprout_warnings)
  if(TARGET sprout::pagmo)
    target_link_libraries(sprout_timing_tests PRIVATE sprout::pagmo)
  endif()
  doctest_discover_tests(sprout_timing_tests TEST_PREFIX "timing: "
    PROPERTIES RUN_SERIAL TRUE LABELS timing)
endif()

# Plugins: the example plugin (examples/) must load; these must be refused (test_plugins.cpp).
foreach(fault wrong_version no_entry duplicate_term)
  add_library(sprout_test_plugin_${fault} MODULE plugins/faulty_plugin.cpp)
  target_compile_definitions(sprout_test_plugin_${fault} PRIVATE SPROUT_TEST_FAULT_${fault})
  target_link_libraries(sprout_test_plugin_${fault} PRIVATE sprout::pipeline sprout_warnings)
  add_dependencies(sprout_tests sprout_test_plugin_${fault})
endforeach()
add_dependencies(sprout_tests sprout_example_plugin sprout_spso_plugin)
# The GDAL module, a library of its own in a shared build only: the suite that checks it is loaded
# on first use only (test_gdal_module.cpp) reports itself skipped in a static one.
if(TARGET sprout_gdal)
  add_library(sprout_test_foreign_module MODULE plugins/foreign_module.cpp)
  add_dependencies(sprout_tests sprout_gdal sprout_test_foreign_module)
  set_source_files_properties(test_gdal_module.cpp PROPERTIES COMPILE_DEFINITIONS
    "SPROUT_GDAL_MODULE=\"$<TARGET_FILE:sprout_gdal>\";SPROUT_CORE_LIBRARY=\"$<TARGET_FILE:sprout_core>\";SPROUT_FOREIGN_MODULE=\"$<TARGET_FILE:sprout_test_foreign_module>\"")
endif()
# Only the plugin suites need the paths (a definition on the whole target would rebuild them all).
set_source_files_properties(test_plugins.cpp test_plugin_cli.cpp PROPERTIES COMPILE_DEFINITIONS
  "SPROUT_EXAMPLE_PLUGIN=\"$<TARGET_FILE:sprout_example_plugin>\";SPROUT_TEST_PLUGIN_DIR=\"$<TARGET_FILE_DIR:sprout_test_plugin_no_entry>\"")

set_source_files_properties(test_spso_plugin.cpp test_plugin_term_cli.cpp PROPERTIES
  COMPILE_DEFINITIONS "SPROUT_SPSO_PLUGIN=\"$<TARGET_FILE:sprout_spso_plugin>\";SPROUT_EXAMPLE_PLUGIN=\"$<TARGET_FILE:sprout_example_plugin>\"")

# The Python module (python/): unit checks, scipy.optimize from an MSPGPP seed, plugins. Plain
# unittest scripts run by the interpreter the module was built for.
if(SPROUT_PYTHON_MODULE_DIR)
  foreach(suite module scipy plugins pagmo scene pickle progress)
    add_test(NAME python.${suite}
             COMMAND ${SPROUT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SPROUT_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1;SPROUT_CLI=$<TARGET_FILE:sprout>;SPROUT_EXAMPLE_PLUGIN=$<TARGET_FILE:sprout_example_plugin>;SPROUT_TEST_PLUGIN_DIR=$<TARGET_FILE_DIR:sprout_test_plugin_wrong_version>")
  endforeach()
else()
  # Without the module the suites are still listed, and CTest counts them as skipped, so that a
  # build without pybind11 (or with SPROUT_BUILD_PYTHON=OFF) says what it did not test.
  foreach(suite module scipy plugins pagmo scene pickle progress)
    add_test(NAME python.${suite}
             COMMAND ${CMAKE_COMMAND} -E echo
                     "SKIPPED: the Python module is not built (SPROUT_BUILD_PYTHON off, or no pybind11 / python3-dev)")
    set_tests_properties(python.${suite} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endforeach()
endif()

# The installed package: `cmake --install` this build into a prefix under the build folder, then
# configure, build and run the consumer project tests/cmake_export against it alone.
set(consumer_sanitize_flags "")
if(SPROUT_SANITIZE)
  list(JOIN SPROUT_SANITIZE_COMPILE_FLAGS " " consumer_sanitize_flags)
endif()
add_test(NAME package.cmake_export
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_export
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                 -DPYTHON=${SPROUT_PYTHON_EXECUTABLE}
                 "-DSANITIZE_FLAGS=${consumer_sanitize_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run_consumer.cmake)
set_tests_properties(package.cmake_export PROPERTIES
  PASS_REGULAR_EXPRESSION "consumer: OK" FAIL_REGULAR_EXPRESSION "CMake Error")

# The 3-D page (--html) in headless chromium (tests/browser/): a binary of its own, so that a
# machine without chromium reports these cases skipped by their exit code (77) rather than
# passing them. Each case starts and stops its own browser, a few seconds each. Not built under
# the sanitizers: chromium is not instrumented, and what they would check of sprout, writing the
# page, test_scene_html.cpp checks there; three browser starts would only lengthen that stage.
if(NOT SPROUT_SANITIZE)
  add_executable(sprout_browser_tests doctest_main.cpp browser/test_scene_browser.cpp)
  target_include_directories(sprout_browser_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(sprout_browser_tests PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  target_link_libraries(sprout_browser_tests PRIVATE doctest::doctest
                        nlohmann_json::nlohmann_json GDAL::GDAL sprout_warnings)
  target_compile_definitions(sprout_browser_tests PRIVATE
    SPROUT_SHARED_DATA_DIR="${SPROUT_SHARED_DATA_DIR}"
    SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPROUT_CLI_PATH="$<TARGET_FILE:sprout>")
  add_dependencies(sprout_browser_tests sprout)
  doctest_discover_tests(sprout_browser_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES SKIP_RETURN_CODE 77 LABELS browser)
endif()

# `sprout batch slurm` on a real one-node Slurm cluster (tests/slurm/cluster, on 127.0.0.1 under a
# temporary folder), against the same manifest run in one process and by GNU parallel. Skipped
# (exit 77, with the reason) without slurmctld, slurmd, sbatch, munged or parallel, or when not
# root. About 45 s, most of it with both cores busy. Not in the sanitized suite: what it adds to
# the batch suites (test_batch_*.cpp, which run there) is the daemons and the scripts, which the
# sanitizers do not see, and under them it takes 130 s of both cores.
if(NOT SPROUT_SANITIZE)
  add_test(NAME slurm.batch
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_batch.sh $<TARGET_FILE:sprout>)
  set_tests_properties(slurm.batch PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 600
                       LABELS slurm)
endif()
