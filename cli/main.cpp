// sprout: plan, evaluate and validate UAV paths. Parsing and output only; see lib/ for the model.
#include <CLI/CLI.hpp>

#include <iostream>
#include <vector>

#include "commands.hpp"
#include "library_words.hpp"
#include "process_clock.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/version.hpp"
#include "whole_numbers.hpp"

namespace {

// Exit codes: 0 success, 1 the job ran but found no usable result, 2 bad input, 3 internal error.
constexpr int kBadInput = 2;
constexpr int kInternalError = 3;

}  // namespace

int main(int argc, char** argv) {
  sprout::cli::mark_process_start();
  CLI::App app{"sprout: three-dimensional UAV path planning over terrain through threat zones",
               "sprout"};
  app.set_version_flag("--version", std::string("sprout ") + sprout::kVersion);
  const std::vector<sprout::cli::Command> commands = {
      sprout::cli::add_validate_command(app), sprout::cli::add_eval_command(app),
      sprout::cli::add_plan_command(app),     sprout::cli::add_bench_command(app),
      sprout::cli::add_list_command(app),     sprout::cli::add_pareto_command(app),
      sprout::cli::add_batch_command(app),    sprout::cli::add_help_command(app),
  };
  // Set after the subcommands exist, so that only the top level keeps stray words: they become
  // the "unknown command" message below instead of CLI11's "A subcommand is required".
  app.allow_extras(true);
  sprout::cli::check_whole_numbers(app);

  try {
    if (const auto code = sprout::cli::answer_help(app, argc, argv)) return *code;
  } catch (const sprout::InputError& e) {
    std::cerr << "sprout: error: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {
    // A value sprout's own checks refused (whole_numbers.hpp): "OPTION: problem", like any.
    std::cerr << "sprout: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const CLI::ParseError& e) {
    std::cerr << "sprout: " << e.what() << "\n(run 'sprout --help' for usage)\n";
    return kBadInput;
  }
  try {
    const auto extras = app.remaining();
    for (const auto& command : commands) {
      if (!command.app->parsed()) continue;
      if (!extras.empty()) {
        std::cerr << "sprout: unexpected argument '" << extras.front() << "' before '"
                  << command.app->get_name() << "'\n";
        return kBadInput;
      }
      return command.run();
    }
    std::string names;
    for (const auto& command : commands)
      names += (names.empty() ? "" : ", ") + command.app->get_name();
    std::cerr << "sprout: "
              << (extras.empty() ? std::string("a command is required")
                                 : "unknown command '" + extras.front() + "'")
              << " (commands: " << names << "; run 'sprout --help' for usage)\n";
    return kBadInput;
  } catch (const sprout::InputError& e) {
    // Whatever the library refused, named as the user typed it (library_words.hpp).
    std::cerr << "sprout: error: " << sprout::cli::in_cli_words(e).what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sprout: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kInternalError;
}
