# The refiners: the only place that includes NLopt or Ipopt headers.
# Debian ships two NLoptConfig.cmake (C and C++ bindings); the C++ one defines NLopt::nlopt_cxx.
find_package(NLopt CONFIG QUIET PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx
             NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  find_package(NLopt CONFIG REQUIRED)
endif()
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ bindings (NLopt::nlopt_cxx, Debian libnlopt-cxx-dev) not found")
endif()
# Global: examples/own_optimizer hands sprout's objective to NLopt itself.
set_target_properties(NLopt::nlopt_cxx PROPERTIES IMPORTED_GLOBAL TRUE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
file(GLOB SPROUT_REFINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sprout_refine ${SPROUT_REFINE_SOURCES})
add_library(sprout::refine ALIAS sprout_refine)
set_target_properties(sprout_refine PROPERTIES OUTPUT_NAME sprout_refine EXPORT_NAME refine
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
# As in plugins/: "sprout/refine/builtin_refiners.hpp" is the name outside sprout.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/include/sprout/refine/builtin_refiners.hpp
     CONTENT "#pragma once\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/builtin_refiners.hpp\"\n")
target_include_directories(sprout_refine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sprout_refine PUBLIC sprout::core
                      PRIVATE NLopt::nlopt_cxx PkgConfig::IPOPT $<BUILD_INTERFACE:sprout_warnings>)

install(TARGETS sprout_refine EXPORT sproutTargets)
# Only the registry: the other headers are the backends' internals (some include Ipopt's own), and
# consumers reach every refiner through the registry by name.
install(FILES builtin_refiners.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout/refine)
