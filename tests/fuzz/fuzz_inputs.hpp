#pragma once
// What each fuzz target does with one input, the way `sprout` would. Shared by the libFuzzer
// targets (fuzz_*.cpp) and the normal test suite (test_fuzz_corpus.cpp), which replays every
// corpus file, crashes found included, so that a fixed crash stays fixed.
//
// Each function returns normally when the input was accepted or refused as bad input
// (sprout::InputError, exit 2 on the command line). Anything else escapes or aborts, and is a
// finding: a crash, a sanitizer report, a leak, another exception (exit 3 on the command line),
// or a broken property (std::logic_error).
#include <string>

namespace sprout::fuzz {

// JSON text as a scenario file: parsed, built and validated (sprout validate); when accepted, its
// straight line is evaluated (sprout eval --straight) and its JSON form must parse back. Paths of
// more than 2^18 check nodes are parsed and checked but not evaluated (see fuzz_inputs.cpp).
void scenario_input(const std::string& text);

// The text of a path file (sprout eval --path FILE): CSV, path JSON, GPX or GeoJSON, the last two
// through a stand-in geographic frame; parsed, every point finite; when its ends are the paper
// scenario's start and target, evaluated and reported. True when it was evaluated.
bool path_input(const std::string& text);

// The bytes of a DEM file, through a GDAL in-memory file: read in file order (cell_size 1) and by
// its georeference. Files declaring more than 4 Mi values or 1000 bands are skipped (see
// fuzz_inputs.cpp).
void dem_input(const std::string& bytes);

// GDAL settings for many inputs in one process (a small block cache, no directory scans). Called
// by the functions above; harmless to call again.
void configure_gdal();

}  // namespace sprout::fuzz
