# The seeders, one folder each, registered by register_builtin_seeders() (builtin_seeders.hpp).
file(GLOB_RECURSE SPROUT_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPROUT_PLUGIN_SOURCES EXCLUDE REGEX "/pagmo/")  # its own, optional target (below)
add_library(sprout_plugins ${SPROUT_PLUGIN_SOURCES})
add_library(sprout::plugins ALIAS sprout_plugins)
set_target_properties(sprout_plugins PROPERTIES OUTPUT_NAME sprout_plugins POSITION_INDEPENDENT_CODE ON)
target_include_directories(sprout_plugins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(sprout_plugins PUBLIC sprout::core PRIVATE sprout_warnings)

# sprout::pagmo, the pagmo2 plugin, when pagmo is found (plugins/pagmo/CMakeLists.txt).
add_subdirectory(pagmo)
