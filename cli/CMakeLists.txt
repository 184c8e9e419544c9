# The `sprout` command: argument parsing and output only; the algorithms live in the libraries.
file(GLOB SPROUT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sprout ${SPROUT_CLI_SOURCES})
find_package(Threads REQUIRED)  # run_watch.cpp: the work runs on a thread of its own
target_link_libraries(sprout PRIVATE sprout::sprout CLI11::CLI11 Threads::Threads sprout_warnings)
# `sprout pareto` (pagmo_loader.hpp), pagmo:* seeders (through the library). Shared: loaded on
# first use, not linked, and not a dependency of `sprout` either: `sprout_modules` (below) and
# the default build make it, so that scripts/demo can plan (with MSPGPP, which needs no pagmo)
# before pagmo's heavy headers are compiled.
if(TARGET sprout::pagmo AND BUILD_SHARED_LIBS)
  # Its headers only: the table of the module's entry points (sprout/pagmo/pagmo_operations.hpp).
  target_include_directories(sprout PRIVATE ${PROJECT_SOURCE_DIR}/plugins/pagmo/include)
  target_compile_definitions(sprout PRIVATE SPROUT_HAVE_PAGMO
                             SPROUT_PAGMO_MODULE_FILE="$<TARGET_FILE_NAME:sprout_pagmo>")
elseif(TARGET sprout::pagmo)
  target_link_libraries(sprout PRIVATE sprout::pagmo)
endif()
if(TARGET sprout_gdal)
  add_dependencies(sprout sprout_gdal)  # loaded, not linked, to read a DEM (lib/gdal/)
endif()
# The modules `sprout` loads at run time, in a shared build: `cmake --build build --target sprout
# sprout_modules` gives a complete command without the tests, examples and the Python module.
add_custom_target(sprout_modules)
if(TARGET sprout_gdal)
  add_dependencies(sprout_modules sprout_gdal)
endif()
if(TARGET sprout::pagmo AND BUILD_SHARED_LIBS)
  add_dependencies(sprout_modules sprout_pagmo)
endif()
file(RELATIVE_PATH SPROUT_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(sprout PROPERTIES INSTALL_RPATH "$ORIGIN/${SPROUT_BIN_TO_LIB}")
install(TARGETS sprout)
