# The GDAL module: the only code that calls GDAL or OGR (DEM files, their CRS, the conversion of a
# DEM's coordinates to WGS 84). The core reaches it through sprout/scenario/gdal_module.hpp.
file(GLOB SPROUT_GDAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(BUILD_SHARED_LIBS)
  # A library of its own that the core dlopens on first use, so that a process that never reads
  # a DEM never maps GDAL's hundred libraries. It is loaded, not linked: a MODULE.
  add_library(sprout_gdal MODULE ${SPROUT_GDAL_SOURCES})
  target_link_libraries(sprout_gdal PRIVATE sprout_core GDAL::GDAL sprout_warnings)
  # The core looks for it in its own folder, in the build tree and installed alike.
  set_target_properties(sprout_gdal PROPERTIES EXPORT_NAME gdal
                        LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:sprout_core>
                        INSTALL_RPATH "$ORIGIN")
  target_compile_definitions(sprout_core PRIVATE
                             SPROUT_GDAL_MODULE_FILE="$<TARGET_FILE_NAME:sprout_gdal>")
  # Where the core's LIBRARY goes too (install(TARGETS)'s default). Exported as sprout::gdal, so
  # that a consumer can find the file (to bundle it, say); nobody links it.
  install(TARGETS sprout_gdal EXPORT sproutTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  # A static core has no folder to look in: the module is part of it, called directly.
  target_sources(sprout_core PRIVATE ${SPROUT_GDAL_SOURCES})
  target_compile_definitions(sprout_core PRIVATE SPROUT_GDAL_LINKED)
  target_link_libraries(sprout_core PRIVATE GDAL::GDAL)
endif()
