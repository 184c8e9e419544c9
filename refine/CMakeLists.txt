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
# One folder per backend: nlopt/ and ipopt/; include/ holds the one public header, the registry.
file(GLOB SPROUT_REFINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/nlopt/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ipopt/*.cpp)
add_library(sprout_refine ${SPROUT_REFINE_SOURCES})
add_library(sprout::refine ALIAS sprout_refine)
set_target_properties(sprout_refine PROPERTIES OUTPUT_NAME sprout_refine EXPORT_NAME refine
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
# The backends' headers (nlopt/..., ipopt/...; some include Ipopt's own) are internals: sprout's
# own tests reach them, an installed package does not, and consumers reach every refiner through
# the registry by name.
target_include_directories(sprout_refine
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sprout_refine PUBLIC sprout::pipeline
                      PRIVATE NLopt::nlopt_cxx PkgConfig::IPOPT $<BUILD_INTERFACE:sprout_warnings>)

install(TARGETS sprout_refine EXPORT sproutTargets)
install(DIRECTORY include/sprout/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout)
