# libFuzzer targets (clang only): the scenario parser, the path-file parser and the DEM reader.
# Their code is in fuzz_inputs.cpp; scripts/fuzz runs them. The core library is compiled once more
# for them, with coverage instrumentation, so that the ordinary tests do not pay for it.
set(SPROUT_FUZZ_FLAGS -fsanitize=fuzzer-no-link ${SPROUT_SANITIZE_COMPILE_FLAGS})
# The fuzzed inputs reach the core and io/ only (scenario and path files, DEMs).
get_target_property(SPROUT_CORE_FUZZ_SOURCES sprout_core SOURCES)
get_target_property(SPROUT_IO_FUZZ_SOURCES sprout_io SOURCES)
list(APPEND SPROUT_CORE_FUZZ_SOURCES ${SPROUT_IO_FUZZ_SOURCES})
# The DEM reader is fuzzed, so the GDAL module is linked in, as in a static build (a shared build
# has it as a target of its own; a static one has its sources in the core's already).
if(TARGET sprout_gdal)
  get_target_property(SPROUT_GDAL_FUZZ_SOURCES sprout_gdal SOURCES)
  list(APPEND SPROUT_CORE_FUZZ_SOURCES ${SPROUT_GDAL_FUZZ_SOURCES})
endif()
# io/'s GPX reader links expat; lib/'s find_package is not seen from this folder.
find_package(EXPAT REQUIRED)
add_library(sprout_core_fuzz STATIC ${SPROUT_CORE_FUZZ_SOURCES})
target_include_directories(sprout_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_compile_options(sprout_core_fuzz PRIVATE ${SPROUT_FUZZ_FLAGS})
target_compile_definitions(sprout_core_fuzz PRIVATE SPROUT_GDAL_LINKED)
target_link_libraries(sprout_core_fuzz
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE GDAL::GDAL PkgConfig::GEOGRAPHICLIB EXPAT::EXPAT ${CMAKE_DL_LIBS} sprout_warnings)

foreach(input scenario path dem)
  add_executable(fuzz_${input} fuzz_${input}.cpp fuzz_inputs.cpp)
  target_compile_options(fuzz_${input} PRIVATE ${SPROUT_FUZZ_FLAGS})
  target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${input} PRIVATE sprout_core_fuzz GDAL::GDAL sprout_warnings)
endforeach()
