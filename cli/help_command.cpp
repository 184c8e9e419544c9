// `sprout help [COMMAND]`: the same text as `sprout --help` or `sprout COMMAND --help`.
#include <iostream>

#include "commands.hpp"
#include "sprout/base/input_error.hpp"

namespace sprout::cli {

Command add_help_command(CLI::App& app) {
  // Listed like any command; main() answers it before parsing (see help_requested), because
  // CLI11 would read "help plan" as the plan command.
  auto* command = app.add_subcommand("help", "Show help for sprout or for one command: help plan");
  return {command, [&app] {
            std::cout << app.help();
            return 0;
          }};
}

std::optional<int> answer_help(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) != "help") return std::nullopt;
  if (argc == 2 || std::string(argv[2]) == "--help" || std::string(argv[2]) == "-h") {
    std::cout << app.help();
    return 0;
  }
  if (argc > 3) throw InputError("help", "takes at most one command name");
  const std::string topic = argv[2];
  for (const auto* sub : app.get_subcommands({})) {
    if (sub->get_name() == topic) {
      std::cout << sub->help(app.get_name());
      return 0;
    }
  }
  throw InputError("help", "there is no command '" + topic + "' (run 'sprout help' for the list)");
}

}  // namespace sprout::cli
