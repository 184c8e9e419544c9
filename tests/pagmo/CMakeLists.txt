# The pagmo2 adapter's suites (built only when pagmo is found): the problem, the algorithms, the
# seeders and the Pareto front, and `sprout pareto` as a user runs it.
file(GLOB SPROUT_PAGMO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(sprout_pagmo_tests ${PROJECT_SOURCE_DIR}/tests/doctest_main.cpp
                                  ${SPROUT_PAGMO_TEST_SOURCES})
target_include_directories(sprout_pagmo_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sprout_pagmo_tests PRIVATE sprout::pagmo doctest::doctest sprout_warnings)
target_compile_definitions(sprout_pagmo_tests PRIVATE
  SPROUT_SHARED_DATA_DIR="${SPROUT_SHARED_DATA_DIR}"
  SPROUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPROUT_CLI_PATH="$<TARGET_FILE:sprout>")
add_dependencies(sprout_pagmo_tests sprout)
# Where the shared `sprout` loads sprout::pagmo from (test_pagmo_loading.cpp); a static build links
# it into the command, and those checks report themselves skipped.
if(BUILD_SHARED_LIBS)
  set_source_files_properties(test_pagmo_loading.cpp PROPERTIES COMPILE_DEFINITIONS
    "SPROUT_PAGMO_MODULE=\"$<TARGET_FILE:sprout_pagmo>\"")
endif()
doctest_discover_tests(sprout_pagmo_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
