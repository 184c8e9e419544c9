#pragma once
// The bad-input catalogue's runner (tests/test_bad_input_*.cpp, listed in docs/reliability.md):
// every bad input goes through the real `sprout` binary, through each command that reads it, and
// must give exit 2, one "sprout: error:" line naming the field, nothing on stdout and no --out
// file.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// Where SPROUT_CATALOGUE_LOG names a file, each refusal is appended to it as one JSON line
// (input, command, exit code, message): docs/reliability.md's table is made from it.
inline void log_refusal(const std::string& what, const std::string& args, const Run& r) {
  const char* log = std::getenv("SPROUT_CATALOGUE_LOG");
  if (log == nullptr || *log == '\0') return;
  const std::string command = args.substr(0, args.find(' '));
  const json line = {{"input", what},
                     {"command", command},
                     {"code", r.code},
                     {"message", lines_of(r.err).empty() ? "" : lines_of(r.err).front()}};
  // Replace, not throw, should a message ever hold bytes that are not UTF-8.
  std::ofstream(log, std::ios::app)
      << line.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
}

// `sprout ARGS` refuses the input `what` as bad input and leaves no out.json behind in `dir`.
inline void check_cli_refuses(const TempDir& dir, const std::string& what, const std::string& args,
                              const std::vector<std::string>& words) {
  CAPTURE(what);
  CAPTURE(args);
  const Run r = run_sprout(dir, args);
  log_refusal(what, args, r);
  check_bad_input(r, words);
  check_no_output_file(dir, "out.json");
}

// validate, eval and plan all refuse the scenario file.
inline void check_refused_by_every_command(const TempDir& dir, const std::string& what,
                                           const std::filesystem::path& file,
                                           const std::vector<std::string>& words) {
  for (const auto& args : scenario_commands(dir, file.string())) {
    check_cli_refuses(dir, what, args, words);
  }
}

// Each entry written as a scenario file, then refused by every command.
inline void check_scenario_catalogue(const std::vector<BadInput>& table) {
  TempDir dir;
  for (const auto& entry : table) {
    check_refused_by_every_command(dir, entry.what, dir.write("scenario.json", entry.text),
                                   entry.words);
  }
}

}  // namespace sprout::test
