#pragma once
// The subcommands of `sprout`. Each adds its subcommand and options to the app and returns the
// subcommand with the action to run once the arguments are parsed (it returns the exit code).
#include <CLI/CLI.hpp>

#include <functional>
#include <optional>

namespace sprout::cli {

using Action = std::function<int()>;

struct Command {
  CLI::App* app;
  Action run;
};

Command add_validate_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_list_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_pareto_command(CLI::App& app);  // pareto_command.cpp; needs pagmo2
Command add_batch_command(CLI::App& app);   // batch_command.cpp: make, run, status, merge
Command add_help_command(CLI::App& app);

// `sprout help [COMMAND]`: prints the help and returns the exit code, or nullopt when argv is
// not a help request. Throws InputError for an unknown command.
std::optional<int> answer_help(CLI::App& app, int argc, char** argv);

}  // namespace sprout::cli
