# sprout::pagmo, the pagmo2 adapter: sprout's path problem as a pagmo2 problem, MSPGPP as a pagmo2 algorithm, pagmo2's
# algorithms as sprout seeders, and Pareto fronts (docs/pagmo.md). Optional: built only when pagmo
# 2.18 or later is found (Debian: libpagmo-dev); everything else builds without it. The only
# target that includes pagmo's headers; whoever links it gets SPROUT_HAVE_PAGMO defined.
find_package(pagmo 2.18 CONFIG QUIET)
if(NOT pagmo_FOUND)
  message(STATUS "sprout: pagmo2 >= 2.18 not found (Debian: libpagmo-dev); building without "
                 "sprout::pagmo, the pagmo:* seeders and 'sprout pareto'")
  return()
endif()
message(STATUS "sprout: pagmo2 ${pagmo_VERSION} found; building sprout::pagmo")

file(GLOB SPROUT_PAGMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sprout_pagmo ${SPROUT_PAGMO_SOURCES})
add_library(sprout::pagmo ALIAS sprout_pagmo)
set_target_properties(sprout_pagmo PROPERTIES OUTPUT_NAME sprout_pagmo EXPORT_NAME pagmo
                      POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
# Installed beside the other libraries (the installed `sprout` command loads it from there), in
# the exported package with its headers: find_package(sprout) then has sprout::pagmo, and finds
# pagmo itself, only when this build had pagmo (cmake/sproutConfig.cmake.in; docs/pagmo.md).
install(TARGETS sprout_pagmo EXPORT sproutTargets)
install(DIRECTORY include/sprout/pagmo/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout/pagmo
        FILES_MATCHING PATTERN "*.hpp")
if(BUILD_SHARED_LIBS)
  # A shared `sprout` command does not link it: it loads it on first use (cli/pagmo_loader.cpp),
  # as a sprout module, from the folder of libsprout_core (sprout/base/module_loader.hpp).
  set_target_properties(sprout_pagmo PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                        $<TARGET_FILE_DIR:sprout_core>)
  # The library offers its seeders to every front end (lib/sprout/extension/pagmo_module.cpp).
  target_compile_definitions(sprout_pipeline
                             PRIVATE SPROUT_PAGMO_MODULE_FILE="$<TARGET_FILE_NAME:sprout_pagmo>")
else()
  # Static: linked wherever it is used, and called directly.
  target_compile_definitions(sprout_pagmo PUBLIC SPROUT_PAGMO_LINKED)
endif()
# Its headers are spelled "sprout/pagmo/<file>.hpp" (include/), where they are installed; above
# the seeders and the refiners, it may use both.
target_include_directories(sprout_pagmo PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(sprout_pagmo PUBLIC SPROUT_HAVE_PAGMO)
# pagmo's and Boost's headers are system headers (an imported target's include directories are
# SYSTEM), so -Werror applies to sprout's code only.
target_link_libraries(sprout_pagmo PUBLIC sprout::plugins sprout::refine sprout::figures Pagmo::pagmo
                      PRIVATE $<BUILD_INTERFACE:sprout_warnings>)
