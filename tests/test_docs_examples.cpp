// Every command in a ```sh block of the user docs is run as written, so that the docs stay true:
// in a fresh folder, with examples/ read from the repository, each must exit 0 (or the code its
// line names with "# exits N"). Commands on the team's DEM are a test of their own, skipped
// (and counted as skipped by CTest) when ../shared is not there.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <filesystem>
#include <regex>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

struct Example {
  std::string command;  // the arguments after "sprout"
  int expected = 0;
};

std::vector<Example> sh_examples(const std::filesystem::path& markdown) {
  std::vector<Example> examples;
  bool in_sh = false;
  const std::regex exits("#\\s*exits\\s+(\\d+)");
  for (const auto& line : lines_of(read_text(markdown))) {
    if (line.rfind("```", 0) == 0) {
      in_sh = !in_sh && line == "```sh";
      continue;
    }
    std::size_t arguments = 0;
    for (const char* prefix : {"sprout ", "build/bin/sprout "}) {
      if (line.rfind(prefix, 0) == 0) arguments = std::string(prefix).size();
    }
    if (!in_sh || arguments == 0) continue;
    Example e;
    std::smatch m;
    if (std::regex_search(line, m, exits)) e.expected = std::stoi(m[1]);
    const std::size_t comment = line.find('#');
    e.command = line.substr(arguments,
                            comment == std::string::npos ? std::string::npos : comment - arguments);
    examples.push_back(e);
  }
  return examples;
}

}  // namespace

// "examples/" in a command is the repository's.
std::string with_examples(const std::string& command) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t hit; (hit = command.find("examples/", at)) != std::string::npos; at = hit + 9) {
    out += command.substr(at, hit - at) + SPROUT_SOURCE_DIR "/examples/";
  }
  return out + command.substr(at);
}

namespace {

// What a README command may print on stdout: a screenful (eval's report is about 1.5 KB).
constexpr std::uintmax_t kReadmeStdoutLimit = 4096;

// Runs every example of the user docs whose use of the shared DEM is `on_dem`; returns how many.
std::size_t run_doc_examples(bool on_dem) {
  TempDir dir;
  std::size_t ran = 0;
  for (const char* doc : {"docs/cli.md", "README.md", "docs/missions.md", "docs/scenario-format.md",
                          "docs/routes.md"}) {
    const auto path = std::filesystem::path(SPROUT_SOURCE_DIR) / doc;
    REQUIRE(std::filesystem::exists(path));
    for (const auto& e : sh_examples(path)) {
      if (contains(e.command, "paper-dem") != on_dem) continue;
      CAPTURE(doc);
      CAPTURE(e.command);
      const std::string command = "cd " + quoted(dir.path().string()) + " && " +
                                  quoted(SPROUT_CLI_PATH) + " " + with_examples(e.command) +
                                  " >" + quoted(dir.file("stdout.txt").string()) + " 2>" +
                                  quoted(dir.file("stderr.txt").string()) + " </dev/null";
      const int status = std::system(command.c_str());
      const std::string err = read_text(dir.file("stderr.txt"));
      CAPTURE(err);
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == e.expected);
      // The README's commands are a new user's first: none floods the terminal (a plan's JSON is
      // 25 KB; they write it to a file and show the one-line summary). `list` is the exception:
      // its listing of every seeder's options is what it is asked for.
      if (std::string(doc) == "README.md" && e.command.rfind("list", 0) != 0) {
        CHECK(std::filesystem::file_size(dir.file("stdout.txt")) <= kReadmeStdoutLimit);
      }
      ++ran;
    }
  }
  return ran;
}

}  // namespace

TEST_CASE("docs: every sprout command in the user docs runs as written") {
  CHECK(run_doc_examples(false) >= 15);
}

// The examples on the team's DEM: skipped, and counted so by CTest, where ../shared is absent.
TEST_CASE("docs: every sprout command on the shared DEM runs as written") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  CHECK(run_doc_examples(true) >= 1);
}
