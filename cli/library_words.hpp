#pragma once
// The library names the fields of its errors in its own words (sprout/pipeline/plan_setup.hpp:
// "iterations", "seeder_options.swarm"); the command line names its options. This is the one
// mapping between the two, so that a message names what the user typed.
#include <utility>

#include "sprout/base/input_error.hpp"

namespace sprout::cli {

// The error with its field (and, where the command line words it differently, its problem) as
// the command line spells it; a field the command line has no option for is kept.
InputError in_cli_words(const InputError& error);

// Runs `work`, rethrowing its InputErrors in the command line's words.
template <class Work>
auto in_cli_words(Work&& work) -> decltype(work()) {
  try {
    return std::forward<Work>(work)();
  } catch (const InputError& e) {
    throw in_cli_words(e);
  }
}

}  // namespace sprout::cli
