# The seeders, one folder each, registered by register_builtin_seeders() (builtin_seeders.hpp).
file(GLOB_RECURSE SPROUT_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPROUT_PLUGIN_SOURCES EXCLUDE REGEX "/pagmo/")  # its own, optional target (below)
add_library(sprout_plugins ${SPROUT_PLUGIN_SOURCES})
add_library(sprout::plugins ALIAS sprout_plugins)
set_target_properties(sprout_plugins PROPERTIES OUTPUT_NAME sprout_plugins EXPORT_NAME plugins
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
# Programs outside sprout include "sprout/plugins/builtin_seeders.hpp", the installed name; in the
# build tree a forwarding header gives that name too, so the examples read as users write them.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/include/sprout/plugins/builtin_seeders.hpp
     CONTENT "#pragma once\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/builtin_seeders.hpp\"\n")
target_include_directories(sprout_plugins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sprout_plugins PUBLIC sprout::core PRIVATE $<BUILD_INTERFACE:sprout_warnings>)

install(TARGETS sprout_plugins EXPORT sproutTargets)
install(FILES builtin_seeders.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout/plugins)

# sprout::pagmo, the pagmo2 plugin, when pagmo is found (plugins/pagmo/CMakeLists.txt).
add_subdirectory(pagmo)
