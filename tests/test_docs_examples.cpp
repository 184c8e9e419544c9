// Every command in a ```sh block of the user docs is run as written, so that the docs stay true:
// in a fresh folder, with examples/ read from the repository, each must exit 0 (or the code its
// line names with "# exits N"). A plain ``` block's "mission: " lines are what the last command
// before it prints on stderr, word for word. Commands on the team's DEM are a test of their own,
// skipped (and counted as skipped by CTest) when ../shared is not there.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

struct Example {
  std::string command;  // the arguments after "sprout"
  int expected = 0;
  std::vector<std::string> stderr_lines;  // documented lines it prints on stderr
};

// The lines a plain block documents word for word: the mission summary (the plan summary beside
// it has a timing in it; error lines in the docs often show a file that is not there).
bool documented_stderr_line(const std::string& line) {
  return line.rfind("mission: ", 0) == 0;
}

std::vector<Example> sh_examples(const std::filesystem::path& markdown) {
  std::vector<Example> examples;
  enum class Block { none, sh, plain, other } block = Block::none;
  const std::regex exits("#\\s*exits\\s+(\\d+)");
  for (const auto& line : lines_of(read_text(markdown))) {
    if (line.rfind("```", 0) == 0) {
      if (block != Block::none) {
        block = Block::none;
      } else {
        block = line == "```sh" ? Block::sh : line == "```" ? Block::plain : Block::other;
      }
      continue;
    }
    if (block == Block::plain && documented_stderr_line(line) && !examples.empty()) {
      examples.back().stderr_lines.push_back(line);
    }
    const bool in_sh = block == Block::sh;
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
                          "docs/routes.md", "docs/algorithms.md", "docs/batch.md"}) {
    const auto path = std::filesystem::path(SPROUT_SOURCE_DIR) / doc;
    REQUIRE(std::filesystem::exists(path));
    for (const auto& e : sh_examples(path)) {
      if (contains(e.command, "paper-dem") != on_dem) continue;
      CAPTURE(doc);
      CAPTURE(e.command);
      const std::string command = "cd " + quoted(dir.path().string()) + " && " +
                                  quoted(SPROUT_CLI_PATH) + " " + with_examples(e.command) + " >" +
                                  quoted(dir.file("stdout.txt").string()) + " 2>" +
                                  quoted(dir.file("stderr.txt").string()) + " </dev/null";
      const int status = std::system(command.c_str());
      const std::string err = read_text(dir.file("stderr.txt"));
      CAPTURE(err);
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == e.expected);
      const auto printed = lines_of(err);
      for (const auto& line : e.stderr_lines) {
        CAPTURE(line);
        CHECK(std::find(printed.begin(), printed.end(), line) != printed.end());
      }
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

namespace {

// docs/cli.md cut at its "## " headings: the command a section documents ("sprout plan ..."),
// or "common" for the Common options, with the section's text.
struct CliSection {
  std::string command;
  std::string text;
  std::vector<std::string> table_options;  // every --option (and -q) in the tables' first cells
};

const std::regex& option_token() {
  static const std::regex token("(^|[^A-Za-z0-9-])(--[a-z][a-z-]*[a-z]|-q)(?![A-Za-z-])");
  return token;
}

std::vector<std::string> options_in(const std::string& text) {
  std::vector<std::string> found;
  for (std::sregex_iterator it(text.begin(), text.end(), option_token()), end; it != end; ++it) {
    found.push_back((*it)[2]);
  }
  return found;
}

bool names_option(const std::string& text, const std::string& option) {
  const auto found = options_in(text);
  return std::find(found.begin(), found.end(), option) != found.end();
}

std::vector<CliSection> cli_sections() {
  std::vector<CliSection> sections;
  const std::regex command_heading("^## `sprout ([a-z]+)");
  const std::string cli = read_text(std::filesystem::path(SPROUT_SOURCE_DIR) / "docs" / "cli.md");
  for (const auto& line : lines_of(cli)) {
    if (line.rfind("## ", 0) == 0) {
      std::smatch m;
      sections.push_back({});
      if (std::regex_search(line, m, command_heading)) sections.back().command = m[1];
      if (line == "## Common options") sections.back().command = "common";
    }
    if (sections.empty()) continue;
    sections.back().text += line + "\n";
    if (line.rfind("| `", 0) == 0) {
      const std::string first_cell = line.substr(0, line.find(" |", 2));
      for (const auto& o : options_in(first_cell)) sections.back().table_options.push_back(o);
    }
  }
  return sections;
}

// The options `sprout COMMAND --help` lists: the first words of its option lines.
std::vector<std::string> help_options(const TempDir& dir, const std::string& command) {
  const std::string file = dir.file("help.txt").string();
  const std::string run = quoted(SPROUT_CLI_PATH) + " " + command + " --help >" + quoted(file);
  REQUIRE(std::system(run.c_str()) == 0);
  std::vector<std::string> options;
  const std::regex option_line("^\\s+(-[a-z],)?(--[a-z][a-z-]*)");
  for (const auto& line : lines_of(read_text(file))) {
    std::smatch m;
    if (std::regex_search(line, m, option_line)) {
      if (m[1].matched) options.push_back(std::string(m[1]).substr(0, 2));
      options.push_back(m[2]);
    }
  }
  return options;
}

}  // namespace

TEST_CASE("docs: every option in docs/cli.md's tables is one the command's --help lists") {
  TempDir dir;
  const auto sections = cli_sections();
  std::vector<std::string> common;
  std::vector<std::string> commands;
  for (const auto& s : sections) {
    if (s.command == "common") common = s.table_options;
    if (!s.command.empty() && s.command != "common" && s.command != "help") {
      commands.push_back(s.command);
    }
  }
  for (const char* expected : {"validate", "eval", "plan", "list", "bench", "pareto"}) {
    CHECK(std::find(commands.begin(), commands.end(), expected) != commands.end());
  }
  REQUIRE(common.size() >= 5);  // --quiet, -q, --json, --out, --plugin
  std::size_t checked = 0;
  for (const auto& s : sections) {
    if (s.command.empty() || s.command == "common" || s.command == "help") continue;
    CAPTURE(s.command);
    const auto listed = help_options(dir, s.command);
    std::vector<std::string> documented = s.table_options;
    documented.insert(documented.end(), common.begin(), common.end());
    for (const auto& option : documented) {
      CAPTURE(option);
      CHECK(std::find(listed.begin(), listed.end(), option) != listed.end());
      ++checked;
    }
    // And the other way: nothing the command takes is left out of its section.
    for (const auto& option : listed) {
      if (option == "--help" || option == "-h") continue;
      CAPTURE(option);
      const bool in_common = std::find(common.begin(), common.end(), option) != common.end();
      CHECK((in_common || names_option(s.text, option)));
    }
  }
  CHECK(checked >= 60);
}
