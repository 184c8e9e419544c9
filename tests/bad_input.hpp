#pragma once
// The bad-input catalogue's runner (tests/test_bad_input_*.cpp, listed in docs/reliability.md):
// every bad input goes through the real `sprout` binary, through each command that reads it, and
// must give exit 2, one "sprout: error:" line naming the field, nothing on stdout and no --out
// file.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace sprout::test {

// One entry of a table: what is wrong (for the report), the input's text, and the words the error
// line must hold (the field first).
struct BadInput {
  std::string what;
  std::string text;
  std::vector<std::string> words;
};

// The commands that read a scenario, each with --out where it writes one. plan gets a small budget
// so that a wrongly accepted input is a quick failure, not a long run.
inline std::vector<std::string> scenario_commands(const TempDir& dir, const std::string& scenario) {
  const std::string out = " --out " + quoted(dir.file("out.json").string());
  return {"validate " + quoted(scenario), "eval " + quoted(scenario) + " --straight" + out,
          "plan " + quoted(scenario) + " --iterations 5 --refine none" + out};
}

// `sprout ARGS` refuses the input as bad input and leaves no out.json behind in `dir`.
inline void check_cli_refuses(const TempDir& dir, const std::string& args,
                              const std::vector<std::string>& words) {
  CAPTURE(args);
  check_bad_input(run_sprout(dir, args), words);
  check_no_output_file(dir, "out.json");
}

// validate, eval and plan all refuse the scenario file.
inline void check_refused_by_every_command(const TempDir& dir, const std::filesystem::path& file,
                                           const std::vector<std::string>& words) {
  for (const auto& args : scenario_commands(dir, file.string()))
    check_cli_refuses(dir, args, words);
}

// Each entry written as a scenario file, then refused by every command.
inline void check_scenario_catalogue(const std::vector<BadInput>& table) {
  TempDir dir;
  for (const auto& entry : table) {
    CAPTURE(entry.what);
    check_refused_by_every_command(dir, dir.write("scenario.json", entry.text), entry.words);
  }
}

}  // namespace sprout::test
