#pragma once
// `sprout batch SUBCOMMAND`: campaigns of plans, one manifest line per plan (docs/batch.md).
// Each subcommand adds itself to the `batch` subcommand and returns its action; batch_command.cpp
// lists them, and a new one joins by one line there.
#include "commands.hpp"

namespace sprout::cli {

Command add_batch_make_command(CLI::App& batch);    // batch_make.cpp
Command add_batch_run_command(CLI::App& batch);     // batch_run.cpp
Command add_batch_status_command(CLI::App& batch);  // batch_status.cpp
Command add_batch_merge_command(CLI::App& batch);   // batch_merge.cpp

}  // namespace sprout::cli
