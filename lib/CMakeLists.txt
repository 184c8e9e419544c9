# The library, one folder per stage of the pipeline (docs/architecture.md). A stage includes only
# the stages below it; tests/test_architecture.cpp reads the includes and holds every file to that.
#
#   sprout::core      base/, scenario/, path/, objective/: the model and the objective; Eigen
#                     (and Boost.Geometry's headers inside scenario/threat_index.cpp)
#   sprout::io        io/: scenario and path files, evaluations as JSON (nlohmann_json)
#   sprout::pipeline  pipeline/, extension/, report/: seed -> refine -> accept, plugins, reports
#   sprout::mission   mission/: ground-station files (GeographicLib)
#   sprout::figures   figures/: SVG figures, the 3-D page (three.js built in)
#   sprout::bench     bench/: the benchmark harness, its report and the runs' statistics
#   sprout::batch     batch/: batch manifests, their results, status and merged tables
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# kVersion is what a plugin is checked against; it must be the project's version.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sprout/base/version.hpp SPROUT_VERSION_LINE
     REGEX "kVersion")
if(NOT SPROUT_VERSION_LINE MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "lib/sprout/base/version.hpp (${SPROUT_VERSION_LINE}) does not say "
                      "${PROJECT_VERSION}, the version in CMakeLists.txt")
endif()

# sprout_stage_library(<name> STAGES <folder>...): the library sprout::<name> built from those
# stage folders, with their headers installed as include/sprout/<folder>/.
function(sprout_stage_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "STAGES")
  set(sources)
  foreach(stage ${arg_STAGES})
    file(GLOB stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sprout/${stage}/*.cpp)
    list(APPEND sources ${stage_sources})
    install(DIRECTORY sprout/${stage}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sprout/${stage}
            FILES_MATCHING PATTERN "*.hpp")
  endforeach()
  add_library(sprout_${name} ${sources})
  add_library(sprout::${name} ALIAS sprout_${name})
  set_target_properties(sprout_${name} PROPERTIES OUTPUT_NAME sprout_${name} EXPORT_NAME ${name}
                        POSITION_INDEPENDENT_CODE ON INSTALL_RPATH "$ORIGIN")
  target_include_directories(sprout_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(sprout_${name} PRIVATE $<BUILD_INTERFACE:sprout_warnings>)
  install(TARGETS sprout_${name} EXPORT sproutTargets)
endfunction()

# Threads: parallel_for's pool. ${CMAKE_DL_LIBS}: dlopen of the GDAL module and of plugins
# (base/module_loader.cpp); both are part of the C library on Debian 12.
sprout_stage_library(core STAGES base scenario path objective)
target_link_libraries(sprout_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
# Boost.Geometry's R-tree (scenario/threat_index.cpp): header-only and included by that file
# alone, so the package needs Boost's headers at build time only.
target_include_directories(sprout_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
# Boost 1.74's geometry headers include a header it has since deprecated; the #pragma message it
# prints on every build is about Boost, not sprout.
target_compile_definitions(sprout_core PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)

# expat reads GPX path files (io/path_gpx.cpp): the XML parser GDAL itself links (Debian:
# libexpat1-dev, which libgdal-dev depends on).
find_package(EXPAT REQUIRED)
sprout_stage_library(io STAGES io)
target_link_libraries(sprout_io PUBLIC sprout::core nlohmann_json::nlohmann_json
                      PRIVATE EXPAT::EXPAT)

sprout_stage_library(pipeline STAGES pipeline extension report)
target_link_libraries(sprout_pipeline PUBLIC sprout::io PRIVATE Threads::Threads ${CMAKE_DL_LIBS})

# GeographicLib places the local frame on the Earth for mission files (mission/geo_frame.cpp).
# GLOBAL: the fuzzers' own copy of the libraries (tests/fuzz/) links it too.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET GLOBAL geographiclib)
sprout_stage_library(mission STAGES mission)
target_link_libraries(sprout_mission PUBLIC sprout::core nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::GEOGRAPHICLIB)

sprout_stage_library(figures STAGES figures)
# The pipeline: the 3-D page of a plan reads its result (scene_plan.hpp).
target_link_libraries(sprout_figures PUBLIC sprout::pipeline)

# The 3-D page (figures/scene_html.hpp) inlines three.js: Debian's libjs-three (r111), the last
# release line that ships a classic three.min.js and examples/js/ controls; a page opened from
# file:// cannot load modules. Built into the library, so the program needs nothing at run time
# and no network at build time (docs/cli.md, "--html").
find_file(SPROUT_THREE_JS three.min.js PATHS /usr/share/javascript/three/build NO_DEFAULT_PATH
          DOC "three.js as a classic script (Debian: libjs-three)")
find_file(SPROUT_THREE_ORBIT_JS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
          DOC "three.js's OrbitControls as a classic script (Debian: libjs-three)")
if(NOT SPROUT_THREE_JS OR NOT SPROUT_THREE_ORBIT_JS)
  message(FATAL_ERROR "three.js not found: install Debian's libjs-three (scripts/setup does), or "
                      "set SPROUT_THREE_JS and SPROUT_THREE_ORBIT_JS to three.min.js and "
                      "examples/js/controls/OrbitControls.js")
endif()
set(scene_page ${CMAKE_CURRENT_SOURCE_DIR}/sprout/figures/scene_page)
foreach(asset "scene_three_js;${SPROUT_THREE_JS}" "scene_orbit_controls_js;${SPROUT_THREE_ORBIT_JS}"
              "scene_page_js;${scene_page}/scene.js" "scene_panel_js;${scene_page}/scene_panel.js"
              "scene_page_css;${scene_page}/scene.css")
  list(GET asset 0 function)
  list(GET asset 1 input)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${function}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DFUNCTION=${function}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${input}" VERBATIM)
  target_sources(sprout_figures PRIVATE ${output})
  # Each on its own: a unity batch would parse nothing shared, and one 850 kB literal file per
  # translation unit keeps the compiler's memory low.
  set_source_files_properties(${output} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()

sprout_stage_library(bench STAGES bench)
target_link_libraries(sprout_bench PUBLIC sprout::pipeline sprout::figures)

sprout_stage_library(batch STAGES batch)
target_link_libraries(sprout_batch PUBLIC sprout::bench)

# GDAL is called from the GDAL module only (gdal/, sprout/scenario/gdal_module.hpp).
add_subdirectory(gdal)
