#pragma once
// Counts and seeds on the command line (--seed, --iterations, --runs, ...: every unsigned option)
// are plain decimal whole numbers. CLI11 reads them with strtoull, which takes "-1" as
// 18446744073709551615, "010" as octal 8 and "0x10" as 16; sprout refuses the first and reads
// the others as decimal, with one message for all.
#include <CLI/CLI.hpp>

namespace sprout::cli {

// Adds the whole-number check to every unsigned option of `app` and of its subcommands.
void check_whole_numbers(CLI::App& app);

}  // namespace sprout::cli
