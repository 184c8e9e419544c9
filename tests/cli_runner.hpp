#pragma once
// Running the real `sprout` binary from a test: exit code, stdout and stderr, and the checks that
// every command-line test shares (no crash, one clean error line, no output file left behind).
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace sprout::test {

using json = nlohmann::json;

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

struct Run {
  bool exited = false;  // ended by exit(), not by a signal
  int code = -1;
  std::string out, err;
};

// Runs `sprout ARGS` with stdout and stderr captured in files of `dir`; `env` (shell words such
// as "NAME=value") is set for that process only.
inline Run run_sprout(const TempDir& dir, const std::string& args, const std::string& env = "") {
  const auto out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = env + " " + quoted(SPROUT_CLI_PATH) + " " + args + " >" +
                              quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  Run r;
  // /bin/sh reports a child killed by signal N as exit code 128 + N.
  r.exited = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) < 128;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// Never a signal, an uncaught exception or an internal error.
inline void check_clean(const Run& r) {
  CAPTURE(r.err);
  CHECK(r.exited);
  CHECK_FALSE(contains(r.err, "terminate called"));
  CHECK_FALSE(contains(r.err, "Aborted"));
  CHECK_FALSE(contains(r.err, "Segmentation"));
  CHECK_FALSE(contains(r.err, "internal error"));
}

// Exit 2, nothing on stdout, exactly one "sprout: error:" line on stderr naming every word.
inline void check_bad_input(const Run& r, const std::vector<std::string>& words) {
  CAPTURE(r.out);
  CAPTURE(r.err);
  check_clean(r);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  const auto lines = lines_of(r.err);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("sprout: error: ", 0) == 0);
  check_holds_every_word(lines[0], words);
}

// --out FILE left nothing behind: neither the file nor its temporary sibling.
inline void check_no_output_file(const TempDir& dir, const std::string& name) {
  CHECK_FALSE(std::filesystem::exists(dir.file(name)));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    CAPTURE(entry.path().string());
    CHECK(entry.path().filename().string().rfind(name + ".tmp", 0) != 0);
  }
}

inline json parse_json(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    FAIL("not valid JSON (" << std::string(e.what()) << "): " << text);
  }
  return {};
}

}  // namespace sprout::test
