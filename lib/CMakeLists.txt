# The core: scenario, terrain, threats, paths, B-splines, cost terms, objective.
file(GLOB SPROUT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sprout/*.cpp)
add_library(sprout_core ${SPROUT_CORE_SOURCES})
add_library(sprout::core ALIAS sprout_core)
set_target_properties(sprout_core PROPERTIES OUTPUT_NAME sprout_core EXPORT_NAME core
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
target_include_directories(sprout_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# GeographicLib places the local frame on the Earth for mission files (geo_reference.cpp).
find_package(PkgConfig REQUIRED)
# GLOBAL: the fuzzers' own copy of the core (tests/fuzz/) links it too.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET GLOBAL geographiclib)
# Threads: refinement runs candidates on a pool of std::threads (refiner.cpp).
find_package(Threads REQUIRED)
# ${CMAKE_DL_LIBS}: dlopen for plugins (plugin_set.cpp) and the GDAL module (gdal_module.cpp).
target_link_libraries(sprout_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::GEOGRAPHICLIB Threads::Threads ${CMAKE_DL_LIBS}
          $<BUILD_INTERFACE:sprout_warnings>)
# GDAL is called from the GDAL module only (gdal/, sprout/gdal_module.hpp).
add_subdirectory(gdal)

# kVersion is what a plugin is checked against; it must be the project's version.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sprout/version.hpp SPROUT_VERSION_LINE REGEX "kVersion")
if(NOT SPROUT_VERSION_LINE MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "lib/sprout/version.hpp (${SPROUT_VERSION_LINE}) does not say "
                      "${PROJECT_VERSION}, the version in CMakeLists.txt")
endif()

install(TARGETS sprout_core EXPORT sproutTargets)
# Every core header is public: none includes GDAL, GeographicLib, NLopt or Ipopt.
install(DIRECTORY sprout/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout FILES_MATCHING
        PATTERN "*.hpp")
