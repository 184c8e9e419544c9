# The seeders, one folder each, registered by register_builtin_seeders()
# (include/sprout/plugins/builtin_seeders.hpp, their one public header).
file(GLOB_RECURSE SPROUT_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPROUT_PLUGIN_SOURCES EXCLUDE REGEX "/pagmo/")  # its own, optional target (below)
add_library(sprout_plugins ${SPROUT_PLUGIN_SOURCES})
add_library(sprout::plugins ALIAS sprout_plugins)
set_target_properties(sprout_plugins PROPERTIES OUTPUT_NAME sprout_plugins EXPORT_NAME plugins
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
# include/: the public header, at its installed path. The seeders' folders (plant_growth/, pso/,
# ...) are their internals: sprout's own tests reach them, an installed package does not.
target_include_directories(sprout_plugins
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sprout_plugins PUBLIC sprout::pipeline
                      PRIVATE $<BUILD_INTERFACE:sprout_warnings>)

install(TARGETS sprout_plugins EXPORT sproutTargets)
install(DIRECTORY include/sprout/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout)

# sprout::pagmo, the pagmo2 adapter, when pagmo is found (pagmo/CMakeLists.txt).
add_subdirectory(pagmo)
