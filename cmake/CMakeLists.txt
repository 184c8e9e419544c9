# The installed CMake package: find_package(sprout) gives sprout::sprout and its parts, sprout::core,
# ::io, ::pipeline, ::mission, ::figures, ::bench, ::batch, ::plugins and ::refine
# (docs/embedding.md), and sprout::pagmo when this build has it (pagmo is optional; plugins/pagmo/).
# Each library's CMakeLists installs its target and headers into the export set sproutTargets;
# this folder writes the set and the config around it.
include(CMakePackageConfigHelpers)
# Read by sproutConfig.cmake.in: find pagmo only for a package that has sprout::pagmo.
if(TARGET sprout_pagmo)
  set(SPROUT_PACKAGE_HAS_PAGMO ON)
else()
  set(SPROUT_PACKAGE_HAS_PAGMO OFF)
endif()
set(SPROUT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sprout)
install(EXPORT sproutTargets NAMESPACE sprout:: DESTINATION ${SPROUT_CMAKE_DIR})
configure_package_config_file(sproutConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/sproutConfig.cmake
                              INSTALL_DESTINATION ${SPROUT_CMAKE_DIR})
# 0.x: a consumer asking for 0.1 accepts 0.1.*, not 0.2 (interfaces may still change).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sproutConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sproutConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sproutConfigVersion.cmake
        DESTINATION ${SPROUT_CMAKE_DIR})
