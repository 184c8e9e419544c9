// The layering of docs/architecture.md, read from the sources' own #include lines: a stage of
// lib/sprout/ includes only the stages below it, the parts above lib/ (plugins/, refine/, the
// pagmo adapter) reach only what they may, and every sprout header has one spelling, the path it
// is installed at.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = SPROUT_SOURCE_DIR;

// The stages of lib/sprout/, lowest first (docs/architecture.md, "The stages").
const std::vector<std::string> kStages = {"base",    "scenario", "path",      "objective",
                                          "io",      "pipeline", "extension", "report",
                                          "mission", "figures",  "bench",     "batch"};

std::size_t rank_of(const std::string& stage) {
  return static_cast<std::size_t>(std::find(kStages.begin(), kStages.end(), stage) -
                                  kStages.begin());
}

struct Include {
  fs::path file;  // relative to the root
  int line;
  std::string target;  // what is between the quotes
};

bool is_source(const fs::path& p) {
  return p.extension() == ".hpp" || p.extension() == ".cpp";
}

// Every quoted include of the sources under `folder` (relative to the root).
std::vector<Include> quoted_includes(const std::string& folder) {
  static const std::regex quoted(R"(^\s*#\s*include\s+"([^"]+)\")");
  std::vector<Include> found;
  for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder)) {
    if (!entry.is_regular_file() || !is_source(entry.path())) continue;
    std::ifstream in(entry.path());
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
      std::smatch m;
      if (std::regex_search(text, m, quoted)) {
        found.push_back({fs::relative(entry.path(), kRoot), line, m[1].str()});
      }
    }
  }
  REQUIRE_MESSAGE(!found.empty(), "no includes under " << folder);
  return found;
}

std::string where(const Include& i) {
  return i.file.string() + ":" + std::to_string(i.line) + " includes \"" + i.target + "\"";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// "sprout/<stage>/..." -> stage; empty when the include is not a lib/ stage's header.
std::string lib_stage(const std::string& target) {
  static const std::regex stage(R"(^sprout/([a-z_]+)/[^/]+\.hpp$)");
  std::smatch m;
  if (!std::regex_match(target, m, stage)) return {};
  const std::string s = m[1].str();
  return rank_of(s) < kStages.size() ? s : std::string{};
}

// The first folder of a path inside `part` ("plugins/pso/swarm.cpp" -> "pso").
std::string family_of(const fs::path& file) {
  auto it = file.begin();
  ++it;
  return it == file.end() ? std::string{} : it->string();
}

}  // namespace

TEST_CASE("architecture: lib/sprout has exactly the documented stages") {
  std::vector<std::string> folders;
  for (const auto& entry : fs::directory_iterator(kRoot / "lib" / "sprout")) {
    CHECK_MESSAGE(entry.is_directory(), entry.path() << " is a file outside every stage");
    if (entry.is_directory()) folders.push_back(entry.path().filename().string());
  }
  std::sort(folders.begin(), folders.end());
  std::vector<std::string> expected = kStages;
  std::sort(expected.begin(), expected.end());
  CHECK(folders == expected);
}

TEST_CASE("architecture: a stage of lib/ includes only itself and the stages below it") {
  std::size_t checked = 0;
  for (const Include& i : quoted_includes("lib/sprout")) {
    const std::string own = family_of(fs::path(i.file).lexically_relative("lib"));
    const std::string used = lib_stage(i.target);
    CAPTURE(where(i));
    REQUIRE_MESSAGE(!used.empty(), "a lib/ file includes only sprout/<stage>/ headers");
    CHECK_MESSAGE(rank_of(used) <= rank_of(own), "stage " << own << " reaches up to " << used);
    ++checked;
  }
  CHECK(checked > 200);
}

TEST_CASE("architecture: the GDAL module uses only base/ and scenario/") {
  for (const Include& i : quoted_includes("lib/gdal")) {
    CAPTURE(where(i));
    const std::string used = lib_stage(i.target);
    const bool local = i.target.find('/') == std::string::npos;
    CHECK((local || used == "base" || used == "scenario"));
  }
}

TEST_CASE("architecture: a seeder uses lib/ and its own folder, never another part's internals") {
  for (const Include& i : quoted_includes("plugins")) {
    const std::string family = family_of(i.file);
    if (family == "pagmo" || family == "include") continue;  // the adapter: its own case
    CAPTURE(where(i));
    const bool own_public = i.target == "sprout/plugins/builtin_seeders.hpp";
    const bool local = i.target.find('/') == std::string::npos;
    const bool own_family = starts_with(i.target, family + "/");
    const bool root_file = i.file.parent_path() == "plugins";  // the registry sees every seeder
    CHECK((!lib_stage(i.target).empty() || own_public || local || own_family || root_file));
  }
}

TEST_CASE("architecture: a refiner backend uses lib/ and its own folder") {
  for (const Include& i : quoted_includes("refine")) {
    const std::string backend = family_of(i.file);  // nlopt, ipopt, include, or a root file
    CAPTURE(where(i));
    const bool lib = !lib_stage(i.target).empty();
    const bool own_public = i.target == "sprout/refine/builtin_refiners.hpp";
    const bool local = i.target.find('/') == std::string::npos;
    const bool root_file = i.file.parent_path() == "refine";  // the registry sees both backends
    const bool backend_header = starts_with(i.target, "nlopt/") || starts_with(i.target, "ipopt/");
    const bool own_backend = starts_with(i.target, backend + "/");
    CHECK((lib || own_public || local || own_backend || (root_file && backend_header)));
  }
}

TEST_CASE("architecture: the pagmo adapter uses lib/, the seeders' and refiners' registries") {
  for (const Include& i : quoted_includes("plugins/pagmo")) {
    CAPTURE(where(i));
    const bool lib = !lib_stage(i.target).empty();
    const bool registries = i.target == "sprout/plugins/builtin_seeders.hpp" ||
                            i.target == "sprout/refine/builtin_refiners.hpp";
    const bool own = starts_with(i.target, "sprout/pagmo/");
    CHECK((lib || registries || own));
  }
}

TEST_CASE("architecture: every sprout header has one spelling, the path it is installed at") {
  // Where the headers spelled "sprout/..." live: lib/, and each part's include/ folder.
  const std::vector<fs::path> roots = {kRoot / "lib", kRoot / "plugins" / "include",
                                       kRoot / "refine" / "include",
                                       kRoot / "plugins" / "pagmo" / "include"};
  std::size_t checked = 0;
  for (const std::string part :
       {"lib", "plugins", "refine", "cli", "python", "tests", "examples"}) {
    for (const Include& i : quoted_includes(part)) {
      if (!starts_with(i.target, "sprout/")) continue;
      CAPTURE(where(i));
      const auto homes = std::count_if(roots.begin(), roots.end(), [&](const fs::path& root) {
        return fs::is_regular_file(root / i.target);
      });
      CHECK(homes == 1);
      ++checked;
    }
  }
  CHECK(checked > 500);
}

TEST_CASE("architecture: every source file has at most 400 lines") {
  for (const std::string part :
       {"lib", "plugins", "refine", "cli", "python", "tests", "examples"}) {
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / part)) {
      if (!entry.is_regular_file()) continue;
      const auto ext = entry.path().extension();
      if (ext != ".hpp" && ext != ".cpp" && ext != ".py") continue;
      std::ifstream in(entry.path());
      const auto lines =
          std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
      CHECK_MESSAGE(lines <= 400, fs::relative(entry.path(), kRoot)
                                      << " has " << lines << " lines");
    }
  }
}
