# A project outside sprout that uses the installed package, as a user's would
# (tests/cmake_export/run_consumer.cmake builds it against a fresh `cmake --install`).
cmake_minimum_required(VERSION 3.20)
project(sprout_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sprout 0.1 REQUIRED)
message(STATUS "sprout ${sprout_VERSION} from ${sprout_DIR}")

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE sprout::sprout)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)

# A plugin, as a user builds one: a shared module that links sprout::pipeline (the seeder and
# cost-term interfaces and the plugin entry point).
add_library(consumer_plugin MODULE consumer_plugin.cpp)
target_link_libraries(consumer_plugin PRIVATE sprout::pipeline)
target_compile_options(consumer_plugin PRIVATE -Wall -Wextra -Wpedantic -Werror)

# SPSO's cost model from sprout's examples (docs/embedding.md), built as a user builds it.
add_library(consumer_spso MODULE ${EXAMPLES_DIR}/spso_plugin.cpp)
target_include_directories(consumer_spso PRIVATE ${EXAMPLES_DIR})
target_link_libraries(consumer_spso PRIVATE sprout::pipeline)
target_compile_options(consumer_spso PRIVATE -Wall -Wextra -Wpedantic -Werror)

# With pagmo2, the package has sprout::pagmo and its headers (docs/pagmo.md's C++ interface).
# run_consumer.cmake checks that a package which installed libsprout_pagmo has it.
if(TARGET sprout::pagmo)
  add_executable(consumer_pagmo consumer_pagmo.cpp)
  target_link_libraries(consumer_pagmo PRIVATE sprout::pagmo)
  target_compile_options(consumer_pagmo PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()
