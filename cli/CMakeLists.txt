# The `sprout` command: argument parsing and output only; the algorithms live in the libraries.
file(GLOB SPROUT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sprout ${SPROUT_CLI_SOURCES})
find_package(Threads REQUIRED)  # run_watch.cpp: the work runs on a thread of its own
target_link_libraries(sprout PRIVATE sprout::sprout CLI11::CLI11 Threads::Threads sprout_warnings)
# `sprout pareto` (pagmo_loader.hpp), pagmo:* seeders (through the library). Shared: loaded on
# first use, not linked.
if(TARGET sprout::pagmo AND BUILD_SHARED_LIBS)
  add_dependencies(sprout sprout_pagmo)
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
file(RELATIVE_PATH SPROUT_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(sprout PROPERTIES INSTALL_RPATH "$ORIGIN/${SPROUT_BIN_TO_LIB}")
install(TARGETS sprout)
