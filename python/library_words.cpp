#include "library_words.hpp"

#include <string>

namespace sprout::python {

InputError in_python_words(const InputError& error) {
  const std::string& field = error.field();
  for (const auto& [member, argument] :
       {std::pair<std::string, std::string>{"seeder_options", "options"},
        {"refiner_options", "refine_options"}}) {
    if (field == member || field.rfind(member + ".", 0) == 0) {
      return InputError(argument + field.substr(member.size()), error.problem());
    }
  }
  return error;
}

}  // namespace sprout::python
