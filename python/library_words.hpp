#pragma once
// The library names the fields of its errors in its own words (sprout/pipeline/plan_setup.hpp);
// the module names them by its keyword arguments: plan(options=...) holds the seeder's options,
// plan(refine_options=...) the refiner's. This is the one mapping between the two.
#include <utility>

#include "sprout/base/input_error.hpp"

namespace sprout::python {

// The error with its field as the module spells it; other fields are kept.
InputError in_python_words(const InputError& error);

// Runs `work`, rethrowing its InputErrors in the module's words.
template <class Work>
auto in_python_words(Work&& work) -> decltype(work()) {
  try {
    return std::forward<Work>(work)();
  } catch (const InputError& e) {
    throw in_python_words(e);
  }
}

}  // namespace sprout::python
