#pragma once
// The one check of a refusal inside the library: the call must throw an InputError for the given
// field whose message holds every given word. Accepting the input, or throwing anything else,
// fails the check (and says which).
#include <doctest/doctest.h>

#include <exception>
#include <string>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "test_support.hpp"

namespace sprout::test {

template <class Call>
void check_input_error(Call&& call, const std::string& field,
                       const std::vector<std::string>& words) {
  try {
    call();
    FAIL_CHECK("accepted, expected an InputError naming '" << field << "'");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(e.field() == field);
    check_holds_every_word(what, words);
  } catch (const std::exception& e) {
    FAIL_CHECK("threw a non-InputError: " << std::string(e.what()));
  }
}

}  // namespace sprout::test
