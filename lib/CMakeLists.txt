# The core: scenario, terrain, threats, paths, B-splines, cost terms, objective.
file(GLOB SPROUT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sprout/*.cpp)
add_library(sprout_core ${SPROUT_CORE_SOURCES})
add_library(sprout::core ALIAS sprout_core)
set_target_properties(sprout_core PROPERTIES OUTPUT_NAME sprout_core POSITION_INDEPENDENT_CODE ON)
target_include_directories(sprout_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# GeographicLib places the local frame on the Earth for mission files (geo_reference.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
target_link_libraries(sprout_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE GDAL::GDAL PkgConfig::GEOGRAPHICLIB sprout_warnings)
