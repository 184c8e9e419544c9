// Pareto fronts by NSGA-II and MOEA/D: non-dominated, feasible by the exact evaluation,
// deterministic; and `sprout pareto` as a user runs it (files, figures, errors, exit codes).
#include <doctest/doctest.h>

#include <pagmo/utils/multi_objective.hpp>

#include "cli_runner.hpp"
#include "pagmo_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/pagmo/pareto_front.hpp"
#include "sprout/pagmo/pareto_report.hpp"

using namespace sprout;
using namespace sprout::pagmo_adapter;

namespace {

const ParetoResult& nsga2_front() {
  static const ParetoResult r = pareto_front(test::paper_problem(), {"nsga2", 32, 25, 4, false});
  return r;
}

// Renders an SVG file to PNG with rsvg-convert; true when it produced a non-empty picture.
bool renders(const test::TempDir& dir, const std::filesystem::path& svg) {
  const auto png = dir.file(svg.stem().string() + ".png");
  const std::string command = "rsvg-convert " + test::quoted(svg.string()) + " -o " +
                              test::quoted(png.string()) + " 2>/dev/null";
  return std::system(command.c_str()) == 0 && std::filesystem::exists(png) &&
         std::filesystem::file_size(png) > 1000;
}

void check_front(const ParetoResult& r) {
  REQUIRE_FALSE(r.front.empty());
  const Objective& objective = *test::paper_problem().objective;
  for (std::size_t i = 0; i < r.front.size(); ++i) {
    CAPTURE(i);
    // Feasible by the exact evaluation of its own path, and its objectives are that evaluation's.
    const Evaluation e = objective.evaluate(r.front[i].path);
    CHECK(e.feasible);
    for (std::size_t k = 0; k < 4; ++k) CHECK(r.front[i].objectives[k] == e.terms[k].value);
    for (std::size_t j = 0; j < r.front.size(); ++j) {
      if (i != j)
        CHECK_FALSE(pagmo::pareto_dominance(r.front[j].objectives, r.front[i].objectives));
    }
  }
}

}  // namespace

TEST_CASE("pareto: NSGA-II's front is non-dominated and feasible by the exact evaluation") {
  const ParetoResult& r = nsga2_front();
  check_front(r);
  CHECK(r.evaluations == 32 * 26);  // the start, then 25 generations
  CHECK(r.front.size() >= 3);
  CHECK(r.objective_names == std::vector<std::string>{"length", "altitude", "threat", "maneuver"});
  // The weighted-sum optimum is the front member of least sum b_i Z_i = Z.
  for (const auto& m : r.front) {
    CHECK(r.front[r.weighted_optimum].evaluation.total <= m.evaluation.total);
  }
  // Ordered by Z1.
  for (std::size_t i = 1; i < r.front.size(); ++i) {
    CHECK(r.front[i - 1].objectives[0] <= r.front[i].objectives[0]);
  }
}

TEST_CASE("pareto: the same seed gives the same front, another seed another") {
  const ParetoResult again = pareto_front(test::paper_problem(), {"nsga2", 32, 25, 4, false});
  const ParetoResult& r = nsga2_front();
  REQUIRE(again.front.size() == r.front.size());
  for (std::size_t i = 0; i < r.front.size(); ++i) {
    CHECK(again.front[i].objectives == r.front[i].objectives);
    CHECK(again.front[i].path == r.front[i].path);
  }
  const ParetoResult other = pareto_front(test::paper_problem(), {"nsga2", 32, 25, 5, false});
  REQUIRE_FALSE(other.front.empty());
  CHECK(other.front.front().objectives != r.front.front().objectives);
}

TEST_CASE("pareto: MOEA/D too") {
  const ParetoResult r = pareto_front(test::paper_problem(), {"moead", 20, 10, 2, false});
  check_front(r);
  CHECK(r.evaluations == 20 * 11);
}

TEST_CASE("pareto: other weights mark another optimum, of least weighted sum") {
  const ParetoResult& r = nsga2_front();
  const std::vector<double> threat_heavy{1, 1, 1000, 1};
  auto weighted = [&](const ParetoMember& m) {
    double z = 0;
    for (std::size_t i = 0; i < 4; ++i) z += threat_heavy[i] * m.objectives[i];
    return z;
  };
  const std::size_t k = weighted_optimum(r, threat_heavy);
  for (const auto& m : r.front) CHECK(weighted(r.front[k]) <= weighted(m));
  const auto highlights = front_highlights(r, r.weights);
  REQUIRE_FALSE(highlights.empty());
  CHECK(highlights.front().member == r.weighted_optimum);
  // The CSV has a header and one row per member; the optimum's flag is set once.
  const std::string csv = pareto_members_csv(r, r.weights);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(r.front.size() + 1));
  CHECK(csv.rfind("member,weighted,Z,length,altitude,threat,maneuver,weighted_optimum", 0) == 0);
}

TEST_CASE("pareto: sprout pareto writes the front, its paths and two figures") {
  test::TempDir dir;
  const auto out = dir.file("front");
  const auto r = test::run_sprout(
      dir, "pareto paper --algorithm nsga2 --population 24 --generations 12 --seed 3 --out " +
               test::quoted(out.string()));
  test::check_clean(r);
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  CHECK(test::contains(r.err, "front members"));
  const auto j = test::parse_json(test::read_text(out / "front.json"));
  CHECK(j.at("status") == "front");
  CHECK(j.at("algorithm") == "nsga2");
  const std::size_t members = j.at("members").size();
  REQUIRE(members >= 1);
  CHECK(j.at("front_size") == members);
  CHECK(j.at("members")[0].at("path").size() == 100);
  CHECK(j.at("members")[0].at("feasible") == true);
  const std::string csv = test::read_text(out / "front.csv");
  CHECK(test::lines_of(csv).size() == members + 1);
  const std::string paths = test::read_text(out / "front-paths.csv");
  CHECK(test::lines_of(paths).size() == 100 * members + 1);
  CHECK(renders(dir, out / "pareto.svg"));
  CHECK(renders(dir, out / "front-top-view.svg"));
  CHECK(test::contains(test::read_text(out / "pareto.svg"), "weighted-sum optimum"));

  // The same seed writes the same front.
  const auto out2 = dir.file("front2");
  const auto r2 =
      test::run_sprout(dir, "pareto paper --population 24 --generations 12 --seed 3 --out " +
                                test::quoted(out2.string()));
  REQUIRE(r2.code == 0);
  CHECK(test::read_text(out2 / "front.csv") == csv);
}

TEST_CASE("pareto: bad input is one line naming the option, exit 2, no folder") {
  test::TempDir dir;
  const std::string out = " --out " + test::quoted(dir.file("o").string());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"pareto paper --algorithm nsga3" + out, "--algorithm"},
      {"pareto paper --population 10" + out, "--population"},  // not a multiple of 4
      {"pareto paper --algorithm moead --population 4" + out, "--population"},
      {"pareto paper --generations 0" + out, "--generations"},
      {"pareto paper --weights 1,2" + out, "--weights"},
      {"pareto paper --weights 1,x,1,1" + out, "--weights"},
      {"pareto paper --weights 0,0,0,0" + out, "--weights"},
      {"pareto paper --control-points 2" + out, "--control-points"},
      {"pareto paper", "--out"},
      {"pareto nowhere.json" + out, "nowhere.json"},
  };
  for (const auto& [arguments, word] : cases) {
    const std::string& args = arguments;  // clang cannot capture a structured binding (CAPTURE)
    CAPTURE(args);
    test::check_bad_input(test::run_sprout(dir, args), {word});
    CHECK_FALSE(std::filesystem::exists(dir.file("o")));
  }
  // --out naming a file.
  dir.write("file", "x");
  test::check_bad_input(
      test::run_sprout(dir, "pareto paper --out " + test::quoted(dir.file("file").string())),
      {"--out"});
}

TEST_CASE("pareto: no feasible member is exit 1, with the reason written") {
  test::TempDir dir;
  const auto scenario = dir.write(
      "walled.json",
      nlohmann::json{{"name", "walled"}, {"threats", sprout::test::walled_in_threats()}}.dump());
  const auto out = dir.file("front");
  const auto r = test::run_sprout(dir, "pareto " + test::quoted(scenario.string()) +
                                           " --population 8 --generations 2 --out " +
                                           test::quoted(out.string()));
  test::check_clean(r);
  CHECK(r.code == 1);
  CHECK(test::contains(r.err, "no feasible member"));
  const auto j = test::parse_json(test::read_text(out / "front.json"));
  CHECK(j.at("status") == "no feasible member");
  CHECK(j.at("members").empty());
  CHECK_FALSE(std::filesystem::exists(out / "pareto.svg"));
}
