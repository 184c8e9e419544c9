// sprout: plan, evaluate and validate UAV paths. Parsing and output only; see lib/ for the model.
#include <CLI/CLI.hpp>

#include <iostream>
#include <vector>

#include "commands.hpp"
#include "sprout/input_error.hpp"
#include "sprout/version.hpp"

namespace {

// Exit codes: 0 success, 1 the job ran but found no usable result, 2 bad input, 3 internal error.
constexpr int kBadInput = 2;
constexpr int kInternalError = 3;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sprout: three-dimensional UAV path planning over terrain through threat zones"};
  app.set_version_flag("--version", std::string("sprout ") + sprout::kVersion);
  app.require_subcommand(1);
  const std::vector<sprout::cli::Command> commands = {
      sprout::cli::add_validate_command(app),
      sprout::cli::add_eval_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sprout: " << e.what() << "\n(run 'sprout --help' for usage)\n";
    return kBadInput;
  }
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const sprout::InputError& e) {
    std::cerr << "sprout: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "sprout: internal error: " << e.what() << "\n";
    return kInternalError;
  }
  return kInternalError;
}
